// STATION.yaml (docs/station.md): a scenario, devices on backends, watchdogs, limits, timing, log.
#include "freefloat/station/station_file.hpp"

#include <algorithm>

#include "freefloat/io/config_reader.hpp"
#include "freefloat/io/scenario.hpp"
#include "freefloat/io/scenario_simulation.hpp"
#include "freefloat/sim/csv_logger.hpp"
#include "freefloat/station/dynamixel_servos.hpp"
#include "freefloat/station/netft_sensor.hpp"

namespace freefloat::station {

namespace {

// One device as the file writes it; its channels are resolved once every device is read.
struct DeviceEntry {
  ConfigReader r;
  std::string name, kind, backend;
  std::vector<std::string> channels;  // joints or inputs; empty: the ones no other device takes
  bool explicit_channels = false;
};

std::vector<std::string> readNameList(const ConfigReader& r) {
  std::vector<std::string> names;
  for (const ConfigReader& item : r.items()) names.push_back(item.string());
  return names;
}

// The channels a device of `kind` may serve: the encoders' joints (encoders, servos), or the
// inputs of its kind.
std::vector<std::string> channelsOfKind(const std::string& kind, const ControlContext& c) {
  if (kind == "encoders" || kind == "servos") return c.encoders;
  std::vector<std::string> out;
  for (const std::string& in : c.inputs)
    if ((kind == "drives") == (in.rfind("V:", 0) == 0)) out.push_back(in);
  return out;
}

WatchdogConfig readWatchdog(const ConfigReader& r) {
  r.expectKeys({"timeout", "stale_ticks", "error_budget", "error_window", "range"});
  WatchdogConfig w;
  if (auto x = r.optional("timeout")) w.timeout = x->positive("s");
  if (auto x = r.optional("stale_ticks")) w.stale_ticks = static_cast<int>(x->number(1, 1e6, "ticks"));
  if (auto x = r.optional("error_budget"))
    w.error_budget = static_cast<std::uint64_t>(x->number(0, 1e12, "errors"));
  if (auto x = r.optional("error_window")) w.error_window = x->positive("s");
  if (auto x = r.optional("range")) {
    w.range = x->numbers();
    for (double v : w.range)
      if (!(v > 0)) throw x->error("a range of " + std::to_string(v), "positive magnitudes, one per channel");
  }
  return w;
}

std::vector<SoftLimit> readBounds(const ConfigReader& r, bool symmetric) {
  std::vector<SoftLimit> out;
  for (const std::string& key : r.keys()) {
    const ConfigReader b = r.at(key);
    if (symmetric) {
      out.push_back({.signal = key, .min = 0.0, .max = b.positive("(units of the signal)/s")});
      continue;
    }
    const std::vector<double> v = b.numbers(2);
    if (!(v[0] < v[1]))
      throw b.error("[" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + "]",
                    "[min, max] with min < max");
    out.push_back({.signal = key, .min = v[0], .max = v[1]});
  }
  return out;
}

SoftLimits readLimits(const ConfigReader& r) {
  r.expectKeys({"positions", "speeds", "efforts", "wrench"});
  SoftLimits l;
  if (auto x = r.optional("positions")) l.positions = readBounds(*x, false);
  if (auto x = r.optional("speeds")) l.speeds = readBounds(*x, true);
  if (auto x = r.optional("efforts")) l.efforts = readBounds(*x, false);
  if (auto x = r.optional("wrench")) {
    l.wrench = x->numbers(6);
    for (double v : l.wrench)
      if (!(v > 0))
        throw x->error("a limit of " + std::to_string(v),
                       "six positive magnitudes [Fx Fy Fz Tx Ty Tz], N and N m");
  }
  return l;
}

std::unique_ptr<ForceTorqueSensor> makeNetFt(const DeviceEntry& d, SimTestbed* sim) {
  const ConfigReader& r = d.r;
  NetFtDriverOptions o;
  if (auto x = r.optional("address")) o.address = x->string();
  if (auto x = r.optional("port")) o.port = static_cast<std::uint16_t>(x->number(1, 65535, ""));
  if (auto x = r.optional("counts_per_force")) o.scale.counts_per_force = x->positive("counts/N");
  if (auto x = r.optional("counts_per_torque")) o.scale.counts_per_torque = x->positive("counts/(N m)");
  if (auto x = r.optional("stream"))
    o.stream = x->choice({"realtime", "buffered"}) == "buffered" ? RdtCommand::kStartBuffered
                                                                 : RdtCommand::kStartRealtime;
  const bool newest = r.has("value") && r.at("value").choice({"average", "newest"}) == "newest";
  std::unique_ptr<NetFtEmulator> emulator;
  if (auto e = r.optional("emulate")) {
    // The box emulated on 127.0.0.1, streaming what the simulated sensor reads.
    e->expectKeys({"rate", "records_per_datagram"});
    if (sim == nullptr)
      throw e->error("an emulated box without a simulated plant", "a scenario run by the sim backend");
    NetFtEmulatorOptions eo;
    eo.scale = o.scale;
    if (auto x = e->optional("rate")) eo.rate_hz = x->number(1, 7000, "Hz");
    if (auto x = e->optional("records_per_datagram"))
      eo.records_per_datagram = static_cast<int>(x->number(1, 40, ""));
    emulator = std::make_unique<NetFtEmulator>([sim](double) { return sim->measuredWrench(); }, eo);
  }
  return std::make_unique<NetFtSensor>(d.name, o, newest, std::move(emulator));
}

// The SR's servos on a Dynamixel bus: per joint its id (and its zero count and sign), the bus's
// timing; `emulate`: MX-28s on a pseudo terminal instead of a port, which are the simulated SR's
// joints when there is a simulated plant (hardware in the loop through the bus), else move by
// their own lag.
std::unique_ptr<PositionServos> makeDynamixel(const DeviceEntry& d, SimTestbed* sim) {
  const ConfigReader& r = d.r;
  DynamixelServosOptions o;
  const ConfigReader ids = r.at("ids");
  for (const std::string& joint : d.channels) {
    if (!ids.has(joint)) throw ids.error("no id for joint " + joint, "an id per joint of `joints`");
    ServoJoint s;
    s.id = static_cast<std::uint8_t>(ids.at(joint).number(0, 252, ""));
    if (auto z = r.optional("zero"); z && z->has(joint))
      s.zero = static_cast<std::int32_t>(z->at(joint).number(0, 4095, "counts"));
    if (auto z = r.optional("sign"); z && z->has(joint)) s.sign = z->at(joint).number() < 0 ? -1 : 1;
    o.servos.push_back(s);
  }
  if (auto x = r.optional("baud")) o.bus.baud = static_cast<int>(x->positive("bit/s"));
  if (auto x = r.optional("return_delay")) o.bus.return_delay_s = x->nonNegative("s");
  if (auto x = r.optional("retries")) o.bus.retries = static_cast<int>(x->number(0, 10, ""));
  if (auto x = r.optional("rate")) o.rate_hz = x->number(1, 1000, "Hz");
  dynamixel::RadioLink link;
  if (auto x = r.optional("link")) {
    x->expectKeys({"latency", "bytes_per_s"});
    if (auto l = x->optional("latency")) o.bus.link_latency_s = link.latency_s = l->nonNegative("s");
    if (auto l = x->optional("bytes_per_s"))
      o.bus.link_bytes_per_s = link.bytes_per_s = l->positive("bytes/s");
  }
  std::unique_ptr<dynamixel::DynamixelEmulator> emulator;
  if (r.has("emulate") && r.at("emulate").choice({"true", "false"}) == "true") {
    std::vector<dynamixel::EmulatedServo> servos;
    servos.reserve(o.servos.size());
    for (const ServoJoint& s : o.servos) servos.push_back({.id = s.id, .position = s.zero});
    emulator = std::make_unique<dynamixel::DynamixelEmulator>(servos, link);
  } else {
    o.port = r.at("port").string();
  }
  auto servos = std::make_unique<DynamixelServos>(d.name, d.channels, o, std::move(emulator));
  if (servos->emulator() != nullptr && sim != nullptr)
    sim->linkEmulatedServos(d.channels, o.servos, *servos->emulator(),
                            r.has("kp") ? r.at("kp").positive("V/rad") : 100.0,
                            r.has("kd") ? r.at("kd").nonNegative("V s/rad") : 2.0);
  return servos;
}

}  // namespace

StationFile loadStation(const std::filesystem::path& path, std::span<const std::string> overrides) {
  ConfigNode root = loadConfigFile(path);
  std::vector<std::string> scenario_overrides;
  for (const std::string& o : overrides) {
    if (o.rfind("scenario.", 0) == 0 && o.find('=') != std::string::npos && o.find('=') > 9)
      scenario_overrides.push_back(o.substr(9));
    else
      applyOverride(root, o);
  }
  const ConfigReader r(root, "");
  r.expectKeys({"name", "scenario", "scenario_set", "servo_motion", "manual", "duration", "autostart",
                "paced", "realtime", "priority", "log", "devices", "watchdogs", "limits"});
  StationFile f;
  f.file = path;
  f.scenario = r.at("scenario").existingFilePath();
  // The file's own changes to the scenario first, the command line's over them.
  if (auto x = r.optional("scenario_set")) {
    std::vector<std::string> own = readNameList(*x);
    for (const std::string& o : own) {
      try {
        checkOverrideSyntax(o);
      } catch (const std::exception& e) {
        throw x->error(e.what(), "KEY.PATH=VALUE");
      }
    }
    scenario_overrides.insert(scenario_overrides.begin(), own.begin(), own.end());
  }
  Scenario scenario = loadScenario(f.scenario, scenario_overrides);
  StationSetup& s = f.setup;
  s.name = r.has("name") ? r.at("name").string() : scenario.name;
  if (s.name.empty()) s.name = path.stem().string();
  s.context = controlContext(scenario.run, scenario.instruments ? &*scenario.instruments : nullptr);
  s.duration = scenario.run.simulation.duration;
  if (r.has("duration"))
    s.duration = r.at("duration").positive("s");
  else if (root.find("duration") != nullptr)  // `duration: ~`: until the operator finalizes
    s.duration = std::numeric_limits<double>::infinity();
  if (auto x = r.optional("autostart")) s.autostart = x->choice({"true", "false"}) == "true";
  if (auto x = r.optional("paced")) s.paced = x->choice({"true", "false"}) == "true";
  if (auto x = r.optional("realtime")) s.realtime = x->choice({"true", "false"}) == "true";
  if (auto x = r.optional("priority")) s.priority = static_cast<int>(x->number(1, 99, ""));
  if (auto log = r.optional("log")) {
    log->expectKeys({"file", "signals", "capacity"});
    if (auto x = log->optional("file")) {
      s.log.file = x->string();
      if (const std::string problem = logFileProblem(s.log.file); !problem.empty())
        throw x->error("cannot be written: " + problem, "a file in a writable folder");
    }
    if (auto x = log->optional("signals")) s.log.signals = readNameList(*x);
    if (auto x = log->optional("capacity"))
      s.log.capacity = static_cast<std::size_t>(x->number(16, 1e8, "records"));
  }

  // The devices: every one the file lists, or all on the simulated plant when it lists none.
  std::vector<DeviceEntry> devices;
  if (auto list = r.optional("devices")) {
    for (const std::string& name : list->keys()) {
      const ConfigReader d = list->at(name);
      try {
        validatePropertyPath("/" + name);
      } catch (const PropertyError&) {
        throw d.error("a device named '" + name + "'", "a name of letters, digits and '_'");
      }
      DeviceEntry e{.r = d, .name = name};
      e.kind = d.at("kind").choice({"force_torque", "encoders", "drives", "thrusters", "servos"});
      e.backend = d.at("backend").choice({"sim", "netft", "dynamixel"});
      if (e.backend == "netft" && e.kind != "force_torque")
        throw d.at("backend").error("netft for a device of kind " + e.kind,
                                    "sim (netft is a force-torque sensor)");
      if (e.backend == "dynamixel" && e.kind != "servos")
        throw d.at("backend").error("dynamixel for a device of kind " + e.kind,
                                    "sim (dynamixel drives servos)");
      if (e.kind == "force_torque") {
        if (e.backend == "sim")
          d.expectKeys({"kind", "backend"});
        else
          d.expectKeys({"kind", "backend", "address", "port", "counts_per_force", "counts_per_torque",
                        "stream", "value", "emulate"});
      } else if (e.kind == "servos") {
        if (e.backend == "sim")
          d.expectKeys({"kind", "backend", "joints", "kp", "kd"});
        else
          d.expectKeys({"kind", "backend", "joints", "port", "baud", "ids", "zero", "sign", "return_delay",
                        "retries", "rate", "link", "emulate", "kp", "kd"});
        e.channels = readNameList(d.at("joints"));
        e.explicit_channels = true;
        for (const std::string& ch : e.channels)
          if (std::find(s.context.inputs.begin(), s.context.inputs.end(), "V:" + ch) ==
              s.context.inputs.end())
            throw d.at("joints").error("'" + ch + "', which has no encoder and voltage input in the scenario",
                                       "the SR's joints");
      } else {
        const char* channels = e.kind == "encoders" ? "joints" : "inputs";
        d.expectKeys({"kind", "backend", channels});
        if (auto x = d.optional(channels)) {
          e.channels = readNameList(*x);
          e.explicit_channels = true;
          const std::vector<std::string> allowed = channelsOfKind(e.kind, s.context);
          for (const std::string& ch : e.channels)
            if (std::find(allowed.begin(), allowed.end(), ch) == allowed.end())
              throw x->error(
                  "'" + ch + "', which the scenario has not as " + std::string(channels) + " of " + e.kind,
                  "one of its " + std::string(channels) + " of that kind");
        }
      }
      devices.push_back(std::move(e));
    }
  } else {
    const ConfigNode empty;
    for (const char* kind : {"force_torque", "encoders", "drives", "thrusters"}) {
      if (std::string(kind) == "force_torque" && scenario.plant.sensor_joints.empty()) continue;
      if (std::string(kind) != "force_torque" && channelsOfKind(kind, s.context).empty()) continue;
      devices.push_back({.r = ConfigReader(empty, "devices"),
                         .name = kind == std::string("force_torque") ? "ft" : kind,
                         .kind = kind,
                         .backend = "sim"});
    }
  }
  // A device without a channel list takes what no listed device took: a servo takes its
  // joint's encoder and its voltage input.
  const auto lists = [&](const DeviceEntry& o, const std::string& ch) {
    return o.explicit_channels && std::find(o.channels.begin(), o.channels.end(), ch) != o.channels.end();
  };
  for (DeviceEntry& e : devices) {
    if (e.kind == "force_torque" || e.explicit_channels) continue;
    for (const std::string& ch : channelsOfKind(e.kind, s.context)) {
      const bool taken = std::any_of(devices.begin(), devices.end(), [&](const DeviceEntry& o) {
        if (o.kind == "servos")
          return e.kind == "encoders" ? lists(o, ch) : (ch.rfind("V:", 0) == 0 && lists(o, ch.substr(2)));
        return o.kind == e.kind && lists(o, ch);
      });
      if (!taken) e.channels.push_back(ch);
    }
  }

  const bool simulated = std::any_of(devices.begin(), devices.end(), [](const DeviceEntry& e) {
    return e.backend == "sim" || e.r.has("emulate");
  });
  std::vector<ControllerSpec> controllers = std::move(scenario.controllers);
  if (simulated) {
    scenario.controllers.clear();  // the station ticks them
    s.sim = std::make_unique<SimTestbed>(makeSimulation(scenario));
  }
  for (const ControllerSpec& spec : controllers) s.controllers.push_back(makeController(spec, s.context));
  for (const DeviceEntry& e : devices) {
    try {
      if (e.kind == "force_torque") {
        if (s.sensor) throw e.r.error("a second force-torque sensor", "one per station");
        s.sensor = e.backend == "sim" ? s.sim->sensor(e.name) : makeNetFt(e, s.sim.get());
      } else if (e.kind == "encoders") {
        s.encoders.push_back(s.sim->encoders(e.name, e.channels));
      } else if (e.kind == "servos") {
        if (e.backend == "sim")
          s.servos.push_back(s.sim->servos(e.name, e.channels, e.r.at("kp").positive("V/rad"),
                                           e.r.has("kd") ? e.r.at("kd").nonNegative("V s/rad") : 0.0));
        else
          s.servos.push_back(makeDynamixel(e, s.sim.get()));
      } else if (e.kind == "drives") {
        s.actuators.push_back(s.sim->drives(e.name, e.channels));
      } else {
        s.actuators.push_back(s.sim->thrusters(e.name, e.channels));
      }
    } catch (const std::invalid_argument& error) {
      throw e.r.error(error.what());
    } catch (const NetFtError& error) {
      throw e.r.error(error.what(), "a Net F/T box that answers");
    } catch (const dynamixel::SerialError& error) {
      throw e.r.error(error.what(), "a serial port that opens");
    }
  }
  if (auto w = r.optional("watchdogs"))
    for (const std::string& name : w->keys()) {
      if (std::none_of(devices.begin(), devices.end(), [&](const DeviceEntry& e) { return e.name == name; }))
        throw w->at(name).error("a watchdog for '" + name + "', which is not a device of `devices`");
      s.watchdogs[name] = readWatchdog(w->at(name));
    }
  if (auto m = r.optional("servo_motion")) {
    // Over every servo joint, in the order of the servo devices and their joints.
    std::size_t joints = 0;
    for (const auto& sv : s.servos) joints += sv->joints().size();
    double last = -1.0;
    for (const ConfigReader& item : m->items()) {
      item.expectKeys({"t", "q"});
      ServoWaypoint w{.t = item.at("t").nonNegative("s"),
                      .q = item.at("q").numbers(static_cast<int>(joints))};
      if (!(w.t > last))
        throw item.at("t").error("a waypoint at " + std::to_string(w.t) + " s", "times that increase");
      last = w.t;
      s.servo_motion.push_back(std::move(w));
    }
  }
  if (auto m = r.optional("manual"))
    for (const std::string& joint : m->keys()) {
      const ConfigReader a = m->at(joint);
      a.expectKeys({"kp", "kd", "speed", "home"});
      if (std::find(s.context.encoders.begin(), s.context.encoders.end(), joint) == s.context.encoders.end())
        throw a.error("a manual axis '" + joint + "' without an encoder", "a platform joint of the scenario");
      s.manual.push_back({.joint = joint,
                          .kp = a.at("kp").positive("V per unit"),
                          .kd = a.has("kd") ? a.at("kd").nonNegative("V s per unit") : 0.0,
                          .speed = a.at("speed").positive("units/s"),
                          .home = a.has("home") ? a.at("home").number() : 0.0});
    }
  if (auto l = r.optional("limits")) {
    s.limits = readLimits(*l);
    try {
      const LimitGuard check(s.limits, s.context);
    } catch (const std::invalid_argument& error) {
      throw l->error(error.what(), "the scenario's encoder joints and inputs");
    }
  }
  return f;
}

}  // namespace freefloat::station
