// `freefloat run` and `freefloat validate` as a user runs them on the shipped scenarios:
// the log's columns and rows, the summary, a diverging run, and a bad file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "command_runner.hpp"

namespace {

using freefloat::test::CommandResult;
using freefloat::test::runFreefloat;
using ::testing::HasSubstr;

std::string scenario(const char* file) { return std::string(FREEFLOAT_SOURCE_DIR) + "/scenarios/" + file; }

std::vector<std::string> lines(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(RunCommand, PlanarSpaceRobotLogsItsColumnsAndKeepsItsMomentum) {
  const auto log = std::filesystem::temp_directory_path() / "freefloat_run_sr.csv";
  std::filesystem::remove(log);
  const CommandResult r = runFreefloat("run " + scenario("planar_space_robot.yaml") +
                                       " --duration 2 --json --quiet --log " + log.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  // 2 s logged every 10 ms from t = 0: 201 rows, and a header.
  EXPECT_EQ(j["log_rows"], 201);
  const auto rows = lines(log);
  ASSERT_EQ(rows.size(), 202u);
  EXPECT_THAT(rows[0], HasSubstr("time[s],/q/root/x[m],/q/root/y[m],/q/root/psi[rad],/q/sr_wheel[rad]"));
  EXPECT_THAT(rows[0], HasSubstr("/sr/momentum/angular/z"));
  EXPECT_THAT(rows[0], HasSubstr("/u/voltage/sr_joint1[V]"));
  EXPECT_EQ(rows.back().substr(0, 2), "2,");
  // Internal torques only: with the shipped integrator the SR's momentum stays at zero, four
  // orders below the errors the campaigns compare (~1e-5).
  const auto& f = j["final"];
  EXPECT_LT(std::abs(f["/sr/momentum/linear/x"].get<double>()), 1e-9);
  EXPECT_LT(std::abs(f["/sr/momentum/linear/y"].get<double>()), 1e-9);
  EXPECT_LT(std::abs(f["/sr/momentum/angular/z"].get<double>()), 1e-9);
  EXPECT_NE(f["/q/sr_joint1"].get<double>(), 0.0) << "the arm moved";
  EXPECT_LE(std::abs(f["/q/sr_wheel"].get<double>()), M_PI) << "the wheel's angle is wrapped";
  std::filesystem::remove(log);
}

TEST(RunCommand, PlanarTestbedLogsTheSensorEveryTick) {
  const auto log = std::filesystem::temp_directory_path() / "freefloat_run_tb.csv";
  const CommandResult r = runFreefloat("run " + scenario("planar_testbed.yaml") +
                                       " --set simulation.duration=0.5 --log " + log.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("sensor wrench: ("));
  EXPECT_THAT(r.out, HasSubstr("log " + log.string() + ": 501 rows"));
  const auto rows = lines(log);
  ASSERT_EQ(rows.size(), 502u);
  EXPECT_EQ(
      rows[0],
      "time[s],/q/rp_x[m],/q/rp_y[m],/q/rp_psi[rad],/ft/wrench/fx[N],/ft/wrench/fy[N],/ft/wrench/fz[N],"
      "/ft/wrench/tx[N.m],/ft/wrench/ty[N.m],/ft/wrench/tz[N.m],/sr/momentum/linear/x[kg.m/s],"
      "/sr/momentum/linear/y[kg.m/s],/sr/momentum/linear/z[kg.m/s],/drive/current/rp_x[A],"
      "/drive/current/rp_y[A],/drive/current/rp_psi[A],/drive/current/sr_wheel[A],"
      "/drive/current/sr_joint1[A],/drive/current/sr_joint2[A],/drive/current/sr_joint3[A],"
      "/drive/current/sr_joint4[A],/ft/measured/fx[N],/ft/measured/fy[N],/ft/measured/fz[N],"
      "/ft/measured/tx[N.m],/ft/measured/ty[N.m],/ft/measured/tz[N.m],/encoder/rp_x[m],/encoder/rp_y[m],"
      "/encoder/rp_psi[rad],/encoder/sr_joint1[rad],/encoder/sr_joint2[rad]");
  std::filesystem::remove(log);
}

TEST(RunCommand, ADivergingRunNamesTimeAndSignalAndKeepsItsLog) {
  // RK4 at 5 ms is past its stability limit for the sensor's 261 Hz mode (1.7 ms).
  const auto log = std::filesystem::temp_directory_path() / "freefloat_run_diverge.csv";
  std::filesystem::remove(log.string() + ".partial");
  const CommandResult r =
      runFreefloat("run " + scenario("planar_testbed.yaml") +
                   " --set 'simulation={integrator: rk4, step: 0.005, control_period: 0.005}'"
                   " --set simulation.on_limit=warn --set log.period=0.005 --log " +
                   log.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("the run diverged at t = "));
  // The first bad signal: non-finite, or too large for its instrument (the state ran away).
  EXPECT_THAT(r.out, ::testing::AnyOf(HasSubstr(" is not finite"), HasSubstr(" ran away")));
  EXPECT_THAT(r.out, HasSubstr("/q/"));
  EXPECT_THAT(r.out, HasSubstr("kept in " + log.string() + ".partial"));
  EXPECT_FALSE(std::filesystem::exists(log));
  const auto rows = lines(log.string() + ".partial");
  ASSERT_GT(rows.size(), 2u);
  // Every row logged is complete: as many fields as the header.
  const auto fields = [](const std::string& s) { return std::count(s.begin(), s.end(), ','); };
  for (const auto& row : rows) EXPECT_EQ(fields(row), fields(rows[0]));
  std::filesystem::remove(log.string() + ".partial");
}

TEST(RunCommand, AnUnstableEmulationStopsAtTheSensorsOverloadAndKeepsItsLog) {
  // The lab's torque loop at the campaign's kp 4 goes unstable with the sensor's one-sample
  // latency (docs/campaign.md): the interface torque grows past the Mini40's 12 N m overload.
  const auto log = std::filesystem::temp_directory_path() / "freefloat_run_overload.csv";
  std::filesystem::remove(log.string() + ".partial");
  const std::string unstable = "run " + scenario("planar_lab.yaml") +
                               " --set controller.force_feedback.torque.kp=4 --duration 1 --quiet";
  const CommandResult r = runFreefloat(unstable + " --set simulation.on_limit=stop --log " + log.string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("stopped at a limit at t = "));
  EXPECT_THAT(r.out, HasSubstr(": /ft/wrench/tz = "));
  EXPECT_THAT(r.out, HasSubstr("is past its overload (sensor joint ft_rz's effort) -12 N m"));
  EXPECT_THAT(r.out, HasSubstr("kept in " + log.string() + ".partial"));
  // The log holds the tick that crossed: its last row is at the time the message names.
  const auto rows = lines(log.string() + ".partial");
  ASSERT_GT(rows.size(), 2u);
  const std::string at = r.out.substr(r.out.find("at t = ") + 7);
  EXPECT_EQ(std::stod(rows.back().substr(0, rows.back().find(','))), std::stod(at.substr(0, at.find(' '))));
  std::filesystem::remove(log.string() + ".partial");

  // Under on_limit: warn the same run completes, exit 0, and says what it crossed.
  const CommandResult warned = runFreefloat(unstable + " --set simulation.on_limit=warn --set log.file=");
  EXPECT_EQ(warned.status, 0) << warned.out;
  EXPECT_THAT(warned.out, HasSubstr("WARNING: at t = "));
  EXPECT_THAT(warned.out, HasSubstr("s past it in all"));
  const CommandResult json =
      runFreefloat(unstable + " --set simulation.on_limit=warn --set log.file= --json");
  const auto events = nlohmann::json::parse(json.out)["limit_events"];
  ASSERT_FALSE(events.empty()) << json.out;
  EXPECT_EQ(events[0]["kind"], "sensor_overload");
  EXPECT_EQ(events[0]["signal"], "/ft/wrench/tz");
  EXPECT_EQ(events[0]["limit"], -12.0);
  EXPECT_LT(events[0]["worst"].get<double>(), -12.0);
}

TEST(RunCommand, EnergyPastItsBoundStopsTheRun) {
  // The wheel spun up by 12 V stores far more than 1 J within the first second.
  const CommandResult r = runFreefloat("run " + scenario("planar_space_robot.yaml") +
                                       " --set simulation.max_energy=1.5 --set log.file=");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("the run diverged at t = "));
  EXPECT_THAT(r.out, HasSubstr("/energy/total = "));
  EXPECT_THAT(r.out, HasSubstr("J is past simulation.max_energy"));
}

TEST(Help, ListsEveryCommand) {
  const CommandResult r = runFreefloat("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* command :
       {"run SCENARIO.yaml", "validate SCENARIO.yaml", "export-urdf SCENARIO.yaml", "eval MODEL.urdf",
        "campaign planar ", "campaign planar-lab", "campaign spatial"})
    EXPECT_THAT(r.out, HasSubstr(command));
}

TEST(ValidateCommand, ShippedScenariosAreValidAndABadOneSaysWhere) {
  for (const char* s : {"planar_space_robot.yaml", "planar_testbed.yaml"}) {
    const CommandResult r = runFreefloat("validate " + scenario(s));
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_THAT(r.out, HasSubstr(": valid"));
  }
  const CommandResult bad =
      runFreefloat("validate " + scenario("planar_testbed.yaml") + " --set simulation.integrater=rk4");
  EXPECT_EQ(bad.status, 1);
  EXPECT_THAT(bad.out,
              HasSubstr("--set simulation.integrater=rk4: simulation.integrater: unknown key (did you mean "
                        "'integrator'?)"));
  const CommandResult glob =
      runFreefloat("validate " + scenario("planar_testbed.yaml") + " --set 'log.signals=[/rp/q/*]'");
  EXPECT_EQ(glob.status, 1);
  EXPECT_THAT(glob.out, HasSubstr("'/rp/q/*' matches no signal"));
  // A log that could not be written is found by validate, not at the end of a run.
  const CommandResult log =
      runFreefloat("validate " + scenario("planar_testbed.yaml") + " --set log.file=/no_such_folder/run.csv");
  EXPECT_EQ(log.status, 1);
  EXPECT_THAT(log.out,
              HasSubstr("--set log.file=/no_such_folder/run.csv: log.file: cannot be written: its folder "
                        "'/no_such_folder' does not exist; expected a file in an existing, writable folder"));
  // A directory given as the scenario: said so, not read as an empty scenario.
  const CommandResult dir = runFreefloat("validate " + std::filesystem::temp_directory_path().string());
  EXPECT_EQ(dir.status, 1);
  EXPECT_THAT(dir.out, HasSubstr("is a directory; expected a configuration file"));
}

TEST(RunCommand, ProgressOffATerminalIsAPeriodicLineAndQuietSilencesIt) {
  // Not a terminal here (the output is piped): a line per FREEFLOAT_PROGRESS_SECONDS to stderr.
  const std::string run =
      "run " + scenario("planar_testbed.yaml") + " --set simulation.duration=0.3 --set log.file=";
  const CommandResult r = runFreefloat(run, "FREEFLOAT_PROGRESS_SECONDS=0 ");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("run: 0.3 / 0.3 simulated s, "));  // the last, always shown once any was
  EXPECT_THAT(r.out, HasSubstr("run: 0.001 / 0.3 simulated s, "));
  const CommandResult quiet = runFreefloat(run + " --quiet", "FREEFLOAT_PROGRESS_SECONDS=0 ");
  ASSERT_EQ(quiet.status, 0) << quiet.out;
  EXPECT_THAT(quiet.out, ::testing::Not(HasSubstr("simulated s, ")));
  // The default period, 10 s, says nothing of a run this short.
  EXPECT_THAT(runFreefloat(run).out, ::testing::Not(HasSubstr("simulated s, ")));
}

TEST(RunCommand, AMalformedSetIsAUsageError) {
  for (const char* bad :
       {"simulation.duration", "=5", "simulation..duration=5", "simulation.=5", "simulation.duration=[1"}) {
    const CommandResult r = runFreefloat("run " + scenario("planar_testbed.yaml") + " --set '" + bad + "'");
    EXPECT_EQ(r.status, 2) << bad << ": " << r.out;
    EXPECT_THAT(r.out, HasSubstr(std::string("--set ") + bad)) << bad;
  }
  // A well-formed --set naming an unknown key is the scenario's error (exit 1), with a suggestion.
  EXPECT_EQ(
      runFreefloat("validate " + scenario("planar_testbed.yaml") + " --set simulation.integrater=rk4").status,
      1);
}

TEST(RunCommand, ALogThatIsADirectoryFailsBeforeTheRun) {
  const std::string folder = std::filesystem::temp_directory_path().string();
  const CommandResult r = runFreefloat("run " + scenario("planar_testbed.yaml") +
                                       " --set simulation.duration=600 --log " + folder);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_THAT(r.out, HasSubstr("cannot be written: '" + folder + "' is a directory"));
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("the run diverged")));
}

}  // namespace

namespace {

TEST(ExportUrdfCommand, TheAssembledPlantReloadsWithTheSameMassMatrix) {
  // With a body override: the export carries the scenario's model, not the URDF it named.
  const auto out = std::filesystem::temp_directory_path() / "freefloat_export.urdf";
  std::filesystem::remove(out);
  CommandResult r = runFreefloat("export-urdf " + scenario("planar_testbed.yaml") +
                                 " --set plant.bodies.sr_link2.mass=0.3 --output " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("load it with --base fixed"));
  // Both through `freefloat eval --json` at one state: the same M, to the digits printed.
  const std::string q = "0.01,0.02,0.3,1e-5,-2e-5,1e-4,1,0.4,-0.3,0.2,-0.1";
  const CommandResult a = runFreefloat("eval " + out.string() + " --q " + q + " --json");
  ASSERT_EQ(a.status, 0) << a.out;
  const CommandResult original = runFreefloat("eval " + std::string(FREEFLOAT_SOURCE_DIR) +
                                              "/models/planar_testbed.urdf --q " + q + " --json");
  ASSERT_EQ(original.status, 0);
  const auto ja = nlohmann::json::parse(a.out), jo = nlohmann::json::parse(original.out);
  EXPECT_NEAR(ja["mass"].get<double>() - jo["mass"].get<double>(), 0.3 - 0.127, 1e-12);  // the override
  std::filesystem::remove(out);
  // Without overrides the dynamics are the URDF's own, entry by entry.
  r = runFreefloat("export-urdf " + scenario("planar_testbed.yaml") + " -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto jb = nlohmann::json::parse(runFreefloat("eval " + out.string() + " --q " + q + " --json").out);
  for (std::size_t i = 0; i < jo["M"].size(); ++i)
    for (std::size_t k = 0; k < jo["M"][i].size(); ++k)
      EXPECT_NEAR(jb["M"][i][k].get<double>(), jo["M"][i][k].get<double>(),
                  1e-12 * std::max(1.0, std::abs(jo["M"][i][k].get<double>())));
  std::filesystem::remove(out);
}

TEST(ExportUrdfCommand, TheComposedTestbedExportsAsOneUrdfThatIsTheSingleOne) {
  // models/planar_testbed_composed.yaml joins three parts; its export is one URDF, the same
  // text as the export of the hand-written planar_testbed.urdf, and it evaluates the same.
  const std::string models = std::string(FREEFLOAT_SOURCE_DIR) + "/models/";
  const CommandResult composed = runFreefloat("export-urdf " + models + "planar_testbed_composed.yaml");
  ASSERT_EQ(composed.status, 0) << composed.out;
  const CommandResult single = runFreefloat("export-urdf " + models + "planar_testbed.yaml");
  ASSERT_EQ(single.status, 0) << single.out;
  EXPECT_EQ(composed.out, single.out);
  const auto out = std::filesystem::temp_directory_path() / "freefloat_export_composed.urdf";
  std::ofstream(out) << composed.out;
  const std::string state =
      " --q 0.01,0.02,0.3,1e-5,-2e-5,1e-4,1,0.4,-0.3,0.2,-0.1 --v 0,0,0,0,0,0,0,1,0,0,0 --json";
  const CommandResult a = runFreefloat("eval " + out.string() + state);
  const CommandResult b = runFreefloat("eval " + models + "planar_testbed.urdf" + state);
  ASSERT_EQ(a.status, 0) << a.out;
  ASSERT_EQ(b.status, 0) << b.out;
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  EXPECT_EQ(ja["joints"], jb["joints"]);  // names, types, q order, parameters
  EXPECT_EQ(ja["M"], jb["M"]);
  EXPECT_EQ(ja["qdd_passive"], jb["qdd_passive"]);
  EXPECT_EQ(ja, jb);  // and everything else eval prints
  std::filesystem::remove(out);
}

}  // namespace
