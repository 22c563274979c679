// URDF import in three passes: tinyxml2 reads the text with line numbers and checks every
// element and number (errors name file, line, element and what was expected); liburdfdom
// then builds the link tree from the same text; the tree is walked depth first, children
// in file order, into a ModelBuilder.
#include "freefloat/io/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <tuple>
#include <unordered_map>

#include "diagnostics.hpp"
#include "freefloat/multibody/model_builder.hpp"

namespace freefloat {

namespace {

using io_detail::closestName;
using io_detail::Diagnostics;
using io_detail::didYouMean;
using io_detail::elementLabel;
using io_detail::formatNumber;
using io_detail::NumberStatus;
using io_detail::Where;
using tinyxml2::XMLElement;

constexpr std::string_view kExtensionPrefix = "freefloat:";
constexpr std::string_view kTreeJointTypes = "revolute, continuous, prismatic or fixed";

enum class UrdfJointKind { Revolute, Continuous, Prismatic, Fixed, Floating, Planar, Unknown };

bool isMoving(UrdfJointKind k) {
  return k == UrdfJointKind::Revolute || k == UrdfJointKind::Continuous || k == UrdfJointKind::Prismatic;
}

/// freefloat's additions to a URDF joint, read from its <freefloat:*> elements.
struct JointExtensions {
  double rotor_inertia = 0.0;
  double gear_ratio = 1.0;
  double armature = 0.0;
  std::optional<JointCompliance> compliance;
};

struct LinkRecord {
  std::string name;
  int line = 0;
  bool has_inertial = false;
  int inertial_line = 0, inertia_line = 0;  // of its <inertial> and <inertia>, 0 if none
  int parent_joint = -1;                    // index into UrdfScan::joints, −1 while none
};

/// A joint's <mimic>: its leader as written, URDF's defaults multiplier 1 and offset 0.
struct MimicRecord {
  std::string leader;
  double multiplier = 1.0, offset = 0.0;
  int line = 0;
};

struct JointRecord {
  std::string name;
  int line = 0;
  UrdfJointKind kind = UrdfJointKind::Unknown;
  std::string type;  // as written
  std::string parent, child;
  int parent_line = 0, child_line = 0;
  JointExtensions extensions;
  std::optional<MimicRecord> mimic;
};

/// What the checking pass learnt: names, lines, file order, the extensions and the root.
struct UrdfScan {
  std::string robot_name;
  int robot_line = 0;
  std::vector<LinkRecord> links;    // in file order
  std::vector<JointRecord> joints;  // in file order, which fixes the q order
  std::unordered_map<std::string, int> link_index, joint_index;
  std::vector<std::vector<int>> child_joints;  // per link: joints in file order
  int root = -1;                               // link index
  bool world_root = false;                     // the root link is named "world": the world itself
  int base = -1;                               // the link a planar or floating root joint moves
  int base_joint = -1;                         // world's fixed joint to `base`, or −1
};

enum class Sign { Any, NonNegative, Positive, NonZero };

std::string inQuotes(std::string_view s) { return "'" + std::string(s) + "'"; }

/// The checking pass over the tinyxml2 document. Gathers every error it finds.
class UrdfScanner {
 public:
  UrdfScanner(Diagnostics& diag, const UrdfOptions& options) : diag_(diag), options_(options) {}

  UrdfScan scan(const XMLElement& robot) {
    scan_.robot_line = robot.GetLineNum();
    const char* name = robot.Attribute("name");
    if (name == nullptr || *name == '\0')
      diag_.error({robot.GetLineNum(), "<robot>"}, "has no name attribute", "<robot name=\"...\">");
    else
      scan_.robot_name = name;
    robot_where_ = Where{robot.GetLineNum(), elementLabel("robot", scan_.robot_name)};
    if (const char* version = robot.Attribute("version");
        version != nullptr && std::string_view(version) != "1.0")
      diag_.error(robot_where_, "version " + inQuotes(version) + " is not supported",
                  "version=\"1.0\" or none");

    static const std::array<std::string_view, 5> kRobotChildren = {"link", "joint", "material", "gazebo",
                                                                   "transmission"};
    for (const XMLElement* e = robot.FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
      const std::string_view tag = e->Name();
      if (tag == "link")
        scanLink(*e);
      else if (tag == "joint")
        scanJoint(*e);
      else if (tag.starts_with(kExtensionPrefix))
        misplacedExtension(*e, robot_where_);
      else
        checkTypo(*e, kRobotChildren, robot_where_);
    }
    if (scan_.links.empty() && diag_.empty())
      diag_.error(robot_where_, "has no <link>", "at least one <link name=\"...\">");
    const std::size_t parts = std::max(scan_.links.size(), scan_.joints.size());
    if (parts > static_cast<std::size_t>(kMaxUrdfLinks)) {
      diag_.error(robot_where_,
                  "has " + std::to_string(scan_.links.size()) + " links and " +
                      std::to_string(scan_.joints.size()) + " joints, more than freefloat's limit of " +
                      std::to_string(kMaxUrdfLinks),
                  "at most " + std::to_string(kMaxUrdfLinks) + " links (kMaxUrdfLinks)");
      tree_known_ = false;
    }
    if (tree_known_) checkTree();
    checkMimics();
    return std::move(scan_);
  }

 private:
  // ---- numbers -----------------------------------------------------------------------

  // Physical ranges, far beyond any robot but short of where double arithmetic overflows in
  // the dynamics (m·r², ½ v·M v): a mass or length past them is a typo or a corrupt file, and
  // would surface later as a NaN. Limits and efforts are not bounded: files write 1e16 for "none".
  static constexpr double kMaxMass = 1e9;      // kg
  static constexpr double kMaxInertia = 1e12;  // kg m^2
  static constexpr double kMaxLength = 1e6;    // m, an origin's offset
  static constexpr const char* kPastPhysical =
      " (a physical range: masses <= 1e9 kg, inertias <= 1e12 kg m^2, "
      "offsets <= 1e6 m)";

  /// One number from attribute `attr` of `e`; nullopt (and an error if required or bad)
  /// when it is missing or wrong. `what` names it in messages ("mass", "ixx").
  std::optional<double> number(const XMLElement& e, const char* attr, Sign sign, const Where& where,
                               std::string_view what, std::string_view expected, bool required = true,
                               double max_abs = std::numeric_limits<double>::infinity()) {
    const char* text = e.Attribute(attr);
    if (text == nullptr) {
      if (required)
        diag_.error(where, "<" + std::string(e.Name()) + "> has no " + attr + " attribute", expected);
      return std::nullopt;
    }
    double x = 0.0;
    switch (parseDecimal(text, x)) {
      case NumberStatus::NotANumber:
        diag_.error(where, std::string(what) + " " + inQuotes(text) + " is not a number", expected);
        return std::nullopt;
      case NumberStatus::NotFinite:
        diag_.error(where, std::string(what) + " " + inQuotes(text) + " is not finite", expected);
        return std::nullopt;
      case NumberStatus::Ok:
        break;
    }
    const std::string shown = std::string(what) + " " + text;
    if ((sign == Sign::NonNegative || sign == Sign::Positive) && x < 0.0) {
      diag_.error(where, shown + " is negative", expected);
      return std::nullopt;
    }
    if (sign == Sign::Positive && x == 0.0) {
      diag_.error(where, shown + " is not positive", expected);
      return std::nullopt;
    }
    if (sign == Sign::NonZero && x == 0.0) {
      diag_.error(where, shown + " is zero", expected);
      return std::nullopt;
    }
    if (std::abs(x) > max_abs) {
      diag_.error(where, shown + " is past " + io_detail::formatNumber(max_abs) + kPastPhysical, expected);
      return std::nullopt;
    }
    return x;
  }

  /// Three numbers "x y z" from attribute `attr`; nullopt when missing or wrong.
  std::optional<Vector3> vector3(const XMLElement& e, const char* attr, const Where& where,
                                 std::string_view what, std::string_view expected, bool required = false,
                                 double max_abs = std::numeric_limits<double>::infinity()) {
    const char* text = e.Attribute(attr);
    if (text == nullptr) {
      if (required)
        diag_.error(where, "<" + std::string(e.Name()) + "> has no " + attr + " attribute", expected);
      return std::nullopt;
    }
    const auto words = io_detail::splitWords(text);
    if (words.size() != 3) {
      diag_.error(where,
                  std::string(what) + " " + inQuotes(text) + " has " + std::to_string(words.size()) +
                      (words.size() == 1 ? " number" : " numbers"),
                  expected);
      return std::nullopt;
    }
    Vector3 v;
    for (int i = 0; i < 3; ++i) {
      const NumberStatus s = parseDecimal(words[i], v[i]);
      if (s != NumberStatus::Ok) {
        diag_.error(where,
                    std::string(what) + " " + inQuotes(text) + " is not three numbers (" +
                        inQuotes(words[i]) +
                        (s == NumberStatus::NotFinite ? " is not finite)" : " is not a number)"),
                    expected);
        return std::nullopt;
      }
    }
    if (v.cwiseAbs().maxCoeff() > max_abs) {
      diag_.error(where,
                  std::string(what) + " " + inQuotes(text) + " is past " + io_detail::formatNumber(max_abs) +
                      kPastPhysical,
                  expected);
      return std::nullopt;
    }
    return v;
  }

  void origin(const XMLElement* e, const Where& owner) {
    if (e == nullptr) return;
    const Where where{e->GetLineNum(), owner.element};
    vector3(*e, "xyz", where, "origin xyz", "three numbers x y z in m", false, kMaxLength);
    vector3(*e, "rpy", where, "origin rpy", "three numbers roll pitch yaw in rad");
  }

  // ---- element names -----------------------------------------------------------------

  /// An element unknown here is ignored (URDF files carry tool-specific ones), unless it is
  /// one edit or two away from a known name: then it is most likely a typo that would lose data.
  template <std::size_t N>
  void checkTypo(const XMLElement& e, const std::array<std::string_view, N>& known, const Where& owner) {
    const std::string_view tag = e.Name();
    if (std::find(known.begin(), known.end(), tag) != known.end()) return;
    if (const auto best = closestName(tag, known)) {
      std::string expected;
      for (std::size_t i = 0; i < N; ++i)
        expected += (i == 0 ? "<" : (i + 1 == N ? " or <" : ", <")) + std::string(known[i]) + ">";
      diag_.error({e.GetLineNum(), owner.element},
                  "unknown element <" + std::string(tag) + "> (did you mean <" + *best + ">?)", expected);
    }
  }

  void misplacedExtension(const XMLElement& e, const Where& owner) {
    diag_.error({e.GetLineNum(), owner.element}, "<" + std::string(e.Name()) + "> is outside a <joint>",
                "freefloat extensions inside the <joint> they describe");
  }

  // ---- links -------------------------------------------------------------------------

  void scanLink(const XMLElement& e) {
    const char* name = e.Attribute("name");
    if (name == nullptr || *name == '\0') {
      diag_.error({e.GetLineNum(), "<link>"}, "has no name attribute", "<link name=\"...\">");
      tree_known_ = false;
      return;
    }
    const Where where{e.GetLineNum(), elementLabel("link", name)};
    if (const auto it = scan_.link_index.find(name); it != scan_.link_index.end()) {
      diag_.error(where,
                  "link name " + inQuotes(name) + " is already used on line " +
                      std::to_string(scan_.links[it->second].line),
                  "unique link names");
      tree_known_ = false;
      return;
    }
    LinkRecord link;
    link.name = name;
    link.line = e.GetLineNum();
    static const std::array<std::string_view, 3> kLinkChildren = {"inertial", "visual", "collision"};
    int inertial_line = 0;
    for (const XMLElement* c = e.FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
      const std::string_view tag = c->Name();
      if (tag == "inertial") {
        if (inertial_line != 0) {
          diag_.error({c->GetLineNum(), where.element},
                      "has a second <inertial> (the first is on line " + std::to_string(inertial_line) + ")",
                      "at most one <inertial> per link");
          continue;
        }
        inertial_line = c->GetLineNum();
        link.has_inertial = true;
        link.inertial_line = inertial_line;
        if (const XMLElement* inertia = c->FirstChildElement("inertia"))
          link.inertia_line = inertia->GetLineNum();
        scanInertial(*c, where);
      } else if (tag.starts_with(kExtensionPrefix)) {
        misplacedExtension(*c, where);
      } else {
        checkTypo(*c, kLinkChildren, where);
      }
    }
    scan_.link_index.emplace(link.name, static_cast<int>(scan_.links.size()));
    scan_.links.push_back(std::move(link));
  }

  void scanInertial(const XMLElement& e, const Where& link) {
    const Where where{e.GetLineNum(), link.element};
    origin(e.FirstChildElement("origin"), link);
    static const std::array<std::string_view, 3> kInertialChildren = {"origin", "mass", "inertia"};
    for (const XMLElement* c = e.FirstChildElement(); c != nullptr; c = c->NextSiblingElement())
      checkTypo(*c, kInertialChildren, link);

    // Zero is allowed (URDF allows it; welded dummy links carry it): the mass a moving body
    // needs is checked on the body, after its welded links are merged.
    constexpr std::string_view kMass = "a mass >= 0 kg";
    if (const XMLElement* mass = e.FirstChildElement("mass"))
      number(*mass, "value", Sign::NonNegative, {mass->GetLineNum(), link.element}, "mass", kMass, true,
             kMaxMass);
    else
      diag_.error(where, "<inertial> has no <mass>", "<mass value=\"...\"/> with " + std::string(kMass));

    const XMLElement* inertia = e.FirstChildElement("inertia");
    if (inertia == nullptr) {
      diag_.error(where, "<inertial> has no <inertia>",
                  "<inertia ixx iyy izz ixy ixz iyz/> about the centre of mass, in kg m^2");
      return;
    }
    const Where at{inertia->GetLineNum(), link.element};
    constexpr std::string_view kMoment = "a principal-axis moment of inertia >= 0 kg m^2";
    constexpr std::string_view kProduct = "a product of inertia in kg m^2";
    number(*inertia, "ixx", Sign::NonNegative, at, "ixx", kMoment, true, kMaxInertia);
    number(*inertia, "iyy", Sign::NonNegative, at, "iyy", kMoment, true, kMaxInertia);
    number(*inertia, "izz", Sign::NonNegative, at, "izz", kMoment, true, kMaxInertia);
    number(*inertia, "ixy", Sign::Any, at, "ixy", kProduct, true, kMaxInertia);
    number(*inertia, "ixz", Sign::Any, at, "ixz", kProduct, true, kMaxInertia);
    number(*inertia, "iyz", Sign::Any, at, "iyz", kProduct, true, kMaxInertia);
    // Positive definiteness and the triangle inequality are checked on the merged body: a
    // welded link's singular or dummy tensor is harmless when the body it joins is physical.
  }

  // ---- joints ------------------------------------------------------------------------

  void scanJoint(const XMLElement& e) {
    const char* name = e.Attribute("name");
    if (name == nullptr || *name == '\0') {
      diag_.error({e.GetLineNum(), "<joint>"}, "has no name attribute", "<joint name=\"...\" type=\"...\">");
      tree_known_ = false;
      return;
    }
    const Where where{e.GetLineNum(), elementLabel("joint", name)};
    if (const auto it = scan_.joint_index.find(name); it != scan_.joint_index.end()) {
      diag_.error(where,
                  "joint name " + inQuotes(name) + " is already used on line " +
                      std::to_string(scan_.joints[it->second].line),
                  "unique joint names");
      tree_known_ = false;
      return;
    }
    JointRecord joint;
    joint.name = name;
    joint.line = e.GetLineNum();
    jointType(e, where, joint);
    linkReference(e, "parent", where, joint.parent, joint.parent_line);
    linkReference(e, "child", where, joint.child, joint.child_line);
    origin(e.FirstChildElement("origin"), where);
    if (isMoving(joint.kind)) axis(e, where);
    limit(e, where, joint.kind);
    dynamics(e, where);

    static const std::array<std::string_view, 9> kJointChildren = {
        "origin",     "parent", "child", "axis", "limit", "dynamics", "mimic", "safety_controller",
        "calibration"};
    std::unordered_map<std::string, int> extension_lines;
    for (const XMLElement* c = e.FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
      const std::string_view tag = c->Name();
      if (tag.starts_with(kExtensionPrefix)) {
        const auto [it, first] = extension_lines.emplace(tag, c->GetLineNum());
        if (!first)
          diag_.error({c->GetLineNum(), where.element},
                      "has a second <" + std::string(tag) + "> (the first is on line " +
                          std::to_string(it->second) + ")",
                      "at most one of each freefloat extension per joint");
        else
          extension(*c, where, joint);
      } else if (tag == "mimic") {
        mimic(*c, where, joint);
      } else {
        checkTypo(*c, kJointChildren, where);
      }
    }
    scan_.joint_index.emplace(joint.name, static_cast<int>(scan_.joints.size()));
    scan_.joints.push_back(std::move(joint));
  }

  /// <mimic joint="leader" multiplier="m" offset="c"/>: its numbers here, its leader once every
  /// joint is known (checkMimics).
  void mimic(const XMLElement& e, const Where& joint, JointRecord& record) {
    const Where where{e.GetLineNum(), joint.element};
    if (record.mimic) {
      diag_.error(where,
                  "has a second <mimic> (the first is on line " + std::to_string(record.mimic->line) + ")",
                  "at most one <mimic> per joint");
      return;
    }
    MimicRecord m;
    m.line = e.GetLineNum();
    const char* leader = e.Attribute("joint");
    if (leader == nullptr || *leader == '\0') {
      diag_.error(where, "<mimic> has no joint attribute",
                  "<mimic joint=\"...\"/> naming the joint it follows");
      return;
    }
    m.leader = leader;
    const auto multiplier = number(e, "multiplier", Sign::NonZero, where, "mimic multiplier",
                                   "a non-zero multiplier m of q = m * q_leader + offset (a zero one "
                                   "would weld the joint: make it fixed)",
                                   false);
    const auto offset = number(e, "offset", Sign::Any, where, "mimic offset",
                               "an offset c of q = multiplier * q_leader + c (rad, or m)", false);
    if ((e.Attribute("multiplier") != nullptr && !multiplier) ||
        (e.Attribute("offset") != nullptr && !offset))
      return;
    m.multiplier = multiplier.value_or(1.0);
    m.offset = offset.value_or(0.0);
    // On a fixed joint a <mimic> has no coordinate to drive: it is ignored, as urdfdom and
    // Pinocchio ignore it (reduced models weld a gripper and keep its <mimic>: Talos's arm).
    if (!isMoving(record.kind)) return;
    record.mimic = m;
  }

  /// Each <mimic>'s leader: an existing moving joint of the follower's kind, other than itself,
  /// and a chain of followers that ends at an independent joint.
  void checkMimics() {
    std::vector<std::string> joint_names;
    joint_names.reserve(scan_.joints.size());
    for (const JointRecord& j : scan_.joints) joint_names.push_back(j.name);
    int suggestions = 0;
    const auto family = [](UrdfJointKind k) {  // continuous and revolute joints both turn
      return k == UrdfJointKind::Prismatic ? std::string("prismatic") : std::string("revolute");
    };
    for (const JointRecord& j : scan_.joints) {
      if (!j.mimic) continue;
      const Where where{j.mimic->line, elementLabel("joint", j.name)};
      const auto it = scan_.joint_index.find(j.mimic->leader);
      if (it == scan_.joint_index.end()) {
        // A suggestion scans every joint name: only for the first few (as for missing links).
        constexpr int kSuggested = 20;
        diag_.error(
            where,
            "<mimic> names joint " + inQuotes(j.mimic->leader) + ", which does not exist" +
                (suggestions++ < kSuggested ? didYouMean(j.mimic->leader, joint_names) : std::string()),
            "the name of a revolute, continuous or prismatic <joint> in this file");
        continue;
      }
      const JointRecord& leader = scan_.joints[it->second];
      if (leader.name == j.name) {
        diag_.error(where, "<mimic> names the joint itself", "another joint to follow");
        continue;
      }
      if (!isMoving(leader.kind)) {
        diag_.error(where,
                    "<mimic> names joint " + inQuotes(leader.name) + " (line " + std::to_string(leader.line) +
                        "), which is " + leader.type + ", so it has no coordinate to follow",
                    "a revolute, continuous or prismatic leader");
        continue;
      }
      if (family(leader.kind) != family(j.kind)) {
        diag_.error(where,
                    "<mimic> makes a " + j.type + " joint follow " + inQuotes(leader.name) + " (line " +
                        std::to_string(leader.line) + "), which is " + leader.type +
                        ": the multiplier would mix radians and metres",
                    "a leader of the same kind (revolute or continuous for a turning joint, prismatic for a "
                    "sliding one)");
        continue;
      }
      // A follower of a follower resolves to the root leader; a loop never does.
      std::vector<int> chain = {scan_.joint_index.at(j.name)};
      std::string path = inQuotes(j.name);
      for (int k = it->second;;) {
        path += " -> " + inQuotes(scan_.joints[k].name);
        if (std::find(chain.begin(), chain.end(), k) != chain.end()) {
          diag_.error(where, "<mimic> joints follow each other in a loop (" + path + ")",
                      "a chain of <mimic> that ends at a joint without <mimic>");
          break;
        }
        chain.push_back(k);
        const auto& next = scan_.joints[k].mimic;
        if (!next) break;
        const auto n = scan_.joint_index.find(next->leader);
        if (n == scan_.joint_index.end() || n->second == k) break;  // reported at its own line
        k = n->second;
      }
    }
  }

  void jointType(const XMLElement& e, const Where& where, JointRecord& joint) {
    const char* type = e.Attribute("type");
    if (type == nullptr) {
      diag_.error(where, "has no type attribute", "type=\"" + std::string(kTreeJointTypes) + "\"");
      return;
    }
    joint.type = type;
    static const std::array<std::pair<std::string_view, UrdfJointKind>, 6> kTypes = {{
        {"revolute", UrdfJointKind::Revolute},
        {"continuous", UrdfJointKind::Continuous},
        {"prismatic", UrdfJointKind::Prismatic},
        {"fixed", UrdfJointKind::Fixed},
        {"floating", UrdfJointKind::Floating},
        {"planar", UrdfJointKind::Planar},
    }};
    for (const auto& [word, kind] : kTypes)
      if (joint.type == word) joint.kind = kind;
    if (joint.kind == UrdfJointKind::Floating || joint.kind == UrdfJointKind::Planar) {
      diag_.error(
          where, "type " + inQuotes(type) + " is not supported inside the tree",
          std::string(kTreeJointTypes) +
              " (the root joint's type is chosen by the caller, with --base fixed, planar or floating)");
    } else if (joint.kind == UrdfJointKind::Unknown) {
      static const std::array<std::string_view, 6> kWords = {"revolute", "continuous", "prismatic",
                                                             "fixed",    "floating",   "planar"};
      diag_.error(where, "unknown joint type " + inQuotes(type) + didYouMean(type, kWords), kTreeJointTypes);
    }
  }

  void linkReference(const XMLElement& e, const char* tag, const Where& where, std::string& name, int& line) {
    const XMLElement* ref = e.FirstChildElement(tag);
    const std::string expected = "<" + std::string(tag) + " link=\"...\"/> naming a link";
    if (ref == nullptr) {
      diag_.error(where, "has no <" + std::string(tag) + ">", expected);
      tree_known_ = false;
      return;
    }
    line = ref->GetLineNum();
    const char* link = ref->Attribute("link");
    if (link == nullptr || *link == '\0') {
      diag_.error({line, where.element}, "<" + std::string(tag) + "> has no link attribute", expected);
      tree_known_ = false;
      return;
    }
    name = link;
  }

  void axis(const XMLElement& e, const Where& joint) {
    const XMLElement* a = e.FirstChildElement("axis");
    if (a == nullptr) return;  // URDF's default, (1, 0, 0)
    const Where where{a->GetLineNum(), joint.element};
    constexpr std::string_view kExpected = "a non-zero direction x y z";
    const auto v = vector3(*a, "xyz", where, "axis", kExpected, true);
    if (v && !(v->norm() > 1e-12))  // ModelBuilder's threshold for normalising it
      diag_.error(where, "axis " + inQuotes(a->Attribute("xyz")) + " has zero length", kExpected);
  }

  void limit(const XMLElement& e, const Where& joint, UrdfJointKind kind) {
    const bool bounded = kind == UrdfJointKind::Revolute || kind == UrdfJointKind::Prismatic;
    const XMLElement* l = e.FirstChildElement("limit");
    const std::string type = kind == UrdfJointKind::Revolute ? "revolute" : "prismatic";
    if (l == nullptr) {
      if (bounded)
        diag_.error(joint, "a " + type + " joint has no <limit>",
                    "<limit lower upper effort velocity/>" +
                        std::string(kind == UrdfJointKind::Revolute
                                        ? " (or type=\"continuous\" for a joint without position limits)"
                                        : ""));
      return;
    }
    const Where where{l->GetLineNum(), joint.element};
    const std::string unit = kind == UrdfJointKind::Prismatic ? "m" : "rad";
    // URDF's defaults: a missing lower or upper is 0.
    const auto lower =
        number(*l, "lower", Sign::Any, where, "lower limit", "a lower position limit in " + unit, false)
            .value_or(0.0);
    const auto upper =
        number(*l, "upper", Sign::Any, where, "upper limit", "an upper position limit in " + unit, false)
            .value_or(0.0);
    number(*l, "effort", Sign::NonNegative, where, "effort limit",
           "an effort limit >= 0 (N m, or N for a prismatic joint)");
    number(*l, "velocity", Sign::NonNegative, where, "velocity limit",
           "a velocity limit >= 0 (rad/s, or m/s for a prismatic joint)");
    if (bounded && lower > upper)
      diag_.error(where,
                  "lower limit " + formatNumber(lower) + " is above upper limit " + formatNumber(upper) +
                      (l->Attribute("lower") == nullptr || l->Attribute("upper") == nullptr
                           ? " (URDF's default for a missing one is 0)"
                           : ""),
                  "lower <= upper");
  }

  void dynamics(const XMLElement& e, const Where& joint) {
    const XMLElement* d = e.FirstChildElement("dynamics");
    if (d == nullptr) return;
    const Where where{d->GetLineNum(), joint.element};
    if (d->Attribute("damping") == nullptr && d->Attribute("friction") == nullptr) {
      diag_.error(where, "<dynamics> has neither damping nor friction",
                  "damping=\"...\" (viscous) and/or friction=\"...\" (Coulomb)");
      return;
    }
    number(*d, "damping", Sign::NonNegative, where, "damping",
           "a viscous friction coefficient >= 0 (N m s/rad, or N s/m)", false);
    number(*d, "friction", Sign::NonNegative, where, "friction", "a Coulomb friction >= 0 (N m, or N)",
           false);
  }

  // ---- freefloat extensions ----------------------------------------------------------

  void extension(const XMLElement& e, const Where& joint, JointRecord& record) {
    const std::string tag = e.Name();
    const std::string kind = tag.substr(kExtensionPrefix.size());
    const Where where{e.GetLineNum(), joint.element};
    static const std::array<std::string_view, 3> kExtensions = {"rotor", "armature", "compliance"};
    if (std::find(kExtensions.begin(), kExtensions.end(), kind) == kExtensions.end()) {
      diag_.error(where,
                  "unknown extension <" + tag + ">" + didYouMean(kind, kExtensions, "<freefloat:", ">"),
                  "<freefloat:rotor>, <freefloat:armature> or <freefloat:compliance>");
      return;
    }
    if (record.kind == UrdfJointKind::Fixed) {
      diag_.error(where, "<" + tag + "> is on a fixed joint",
                  "it on a revolute, continuous or prismatic joint");
      return;
    }
    JointExtensions& x = record.extensions;
    if (kind == "rotor") {
      static const std::array<std::string_view, 2> kAttributes = {"inertia", "gear_ratio"};
      attributes(e, kAttributes, where);
      x.rotor_inertia =
          number(e, "inertia", Sign::NonNegative, where, tag + " inertia", "a rotor inertia J_m >= 0 kg m^2")
              .value_or(0.0);
      x.gear_ratio = number(e, "gear_ratio", Sign::NonZero, where, tag + " gear_ratio",
                            "a non-zero gear ratio N (rotor rate / joint rate)", false)
                         .value_or(1.0);
    } else if (kind == "armature") {
      static const std::array<std::string_view, 1> kAttributes = {"value"};
      attributes(e, kAttributes, where);
      x.armature = number(e, "value", Sign::NonNegative, where, tag + " value",
                          "an armature >= 0 (kg m^2, or kg for a prismatic joint)")
                       .value_or(0.0);
    } else {
      static const std::array<std::string_view, 3> kAttributes = {"stiffness", "damping", "rest"};
      attributes(e, kAttributes, where);
      JointCompliance c;
      c.stiffness = number(e, "stiffness", Sign::Positive, where, tag + " stiffness",
                           "a stiffness k > 0 (N m/rad, or N/m for a prismatic joint)")
                        .value_or(0.0);
      c.damping = number(e, "damping", Sign::NonNegative, where, tag + " damping",
                         "a damping d >= 0 (N m s/rad, or N s/m)", false)
                      .value_or(0.0);
      c.rest = number(e, "rest", Sign::Any, where, tag + " rest", "a rest position q0 (rad, or m)", false)
                   .value_or(0.0);
      x.compliance = c;
    }
  }

  /// An extension attribute unknown to freefloat is an error: a misspelt one would be lost.
  template <std::size_t N>
  void attributes(const XMLElement& e, const std::array<std::string_view, N>& known, const Where& where) {
    for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a != nullptr; a = a->Next()) {
      const std::string_view name = a->Name();
      if (std::find(known.begin(), known.end(), name) != known.end()) continue;
      std::string expected;
      for (std::size_t i = 0; i < N; ++i)
        expected += (i == 0 ? "" : (i + 1 == N ? " or " : ", ")) + std::string(known[i]);
      diag_.error(
          where,
          "<" + std::string(e.Name()) + "> has unknown attribute " + inQuotes(name) + didYouMean(name, known),
          expected);
    }
  }

  // ---- the tree ----------------------------------------------------------------------

  /// "a -> b -> a": the loop of parent links above `start`, which never reaches a root.
  std::string cycleFrom(int start, int& last_joint) const {
    std::vector<int> seen(scan_.links.size(), -1);
    std::vector<int> path;
    int l = start;
    while (seen[l] < 0) {
      seen[l] = static_cast<int>(path.size());
      path.push_back(l);
      l = scan_.link_index.at(scan_.joints[scan_.links[l].parent_joint].parent);
    }
    // The loop is path[seen[l]..], walking child → parent; print it parent → child.
    std::vector<int> loop(path.begin() + seen[l], path.end());
    std::reverse(loop.begin(), loop.end());
    std::string text;
    last_joint = -1;
    for (int k : loop) {
      text += scan_.links[k].name + " -> ";
      last_joint = std::max(last_joint, scan_.links[k].parent_joint);
    }
    return text + scan_.links[loop.front()].name;
  }

  void checkTree() {
    if (scan_.links.empty()) return;
    std::vector<std::string> link_names;
    link_names.reserve(scan_.links.size());
    for (const auto& l : scan_.links) link_names.push_back(l.name);
    const std::size_t errors_before = diag_.count();
    int suggestions = 0;

    for (std::size_t ji = 0; ji < scan_.joints.size(); ++ji) {
      const JointRecord& j = scan_.joints[ji];
      const std::string label = elementLabel("joint", j.name);
      bool known = !j.parent.empty() && !j.child.empty();
      for (const auto& [role, name, line] :
           {std::tuple{"parent", &j.parent, j.parent_line}, std::tuple{"child", &j.child, j.child_line}}) {
        if (name->empty() || scan_.link_index.contains(*name)) continue;
        // A suggestion scans every link name: only for the first few, or a file of many
        // broken joints would cost links × joints.
        constexpr int kSuggested = 20;
        diag_.error({line, label},
                    std::string(role) + " link " + inQuotes(*name) + " does not exist" +
                        (suggestions++ < kSuggested ? didYouMean(*name, link_names) : std::string()),
                    "the name of a <link> in this file");
        known = false;
      }
      if (!known) continue;
      if (j.parent == j.child) {
        diag_.error({j.child_line, label}, "parent and child are the same link " + inQuotes(j.child),
                    "a joint between two different links");
        continue;
      }
      LinkRecord& child = scan_.links[scan_.link_index.at(j.child)];
      if (child.parent_joint >= 0) {
        const JointRecord& first = scan_.joints[child.parent_joint];
        diag_.error({j.child_line, label},
                    "link " + inQuotes(j.child) + " already has parent joint " + inQuotes(first.name) +
                        " (line " + std::to_string(first.line) + "), so it would have two parents",
                    "each link to be the child of at most one joint (a tree)");
        continue;
      }
      child.parent_joint = static_cast<int>(ji);
    }
    if (diag_.count() != errors_before) return;  // the root and cycle checks would mislead

    std::vector<int> roots;
    for (std::size_t l = 0; l < scan_.links.size(); ++l)
      if (scan_.links[l].parent_joint < 0) roots.push_back(static_cast<int>(l));
    if (roots.size() > 1) {
      std::string list;
      for (std::size_t k = 0; k < roots.size(); ++k)
        list += (k == 0 ? "" : ", ") + inQuotes(scan_.links[roots[k]].name) + " (line " +
                std::to_string(scan_.links[roots[k]].line) + ")";
      diag_.error(robot_where_,
                  "no unique root: " + std::to_string(roots.size()) + " links have no parent joint: " + list,
                  "exactly one root link; connect the others to the tree with joints");
      return;
    }

    scan_.child_joints.assign(scan_.links.size(), {});
    for (std::size_t ji = 0; ji < scan_.joints.size(); ++ji)
      scan_.child_joints[scan_.link_index.at(scan_.joints[ji].parent)].push_back(static_cast<int>(ji));
    std::vector<bool> reached(scan_.links.size(), false);
    if (roots.size() == 1) {
      std::vector<int> stack = {roots[0]};
      while (!stack.empty()) {
        const int l = stack.back();
        stack.pop_back();
        reached[l] = true;
        for (int ji : scan_.child_joints[l]) stack.push_back(scan_.link_index.at(scan_.joints[ji].child));
      }
    }
    for (std::size_t l = 0; l < scan_.links.size(); ++l) {
      if (reached[l]) continue;
      int last_joint = -1;
      const std::string cycle = cycleFrom(static_cast<int>(l), last_joint);
      const JointRecord& j = scan_.joints[last_joint];
      diag_.error({j.line, elementLabel("joint", j.name)},
                  "the joints form a cycle (" + cycle + ")" +
                      (roots.empty() ? std::string(", so no link is the root") : std::string()),
                  "a tree: one root link, which is no joint's child, and one parent for every other link");
      return;
    }
    scan_.root = roots[0];
    checkBase();
  }

  /// A root link named "world" is the world (URDF's convention): under a moving base the
  /// root joint moves the one link welded to it instead.
  void checkBase() {
    scan_.base = scan_.root;
    const LinkRecord& root = scan_.links[scan_.root];
    scan_.world_root = root.name == "world";
    if (options_.root == RootJoint::Fixed) return;
    const std::string base = toString(options_.root);
    if (const auto it = scan_.joint_index.find("root"); it != scan_.joint_index.end())
      diag_.error({scan_.joints[it->second].line, elementLabel("joint", "root")},
                  "the name 'root' is reserved for the " + base + " root joint", "another joint name");
    if (!scan_.world_root) return;
    const std::vector<int>& below = scan_.child_joints[scan_.root];
    if (below.size() == 1 && scan_.joints[below[0]].kind == UrdfJointKind::Fixed) {
      scan_.base_joint = below[0];
      scan_.base = scan_.link_index.at(scan_.joints[below[0]].child);
      return;
    }
    std::string list;
    for (std::size_t k = 0; k < below.size(); ++k)
      list += (k == 0 ? "" : ", ") + inQuotes(scan_.joints[below[k]].name) + " (" +
              scan_.joints[below[k]].type + ")";
    diag_.error({root.line, elementLabel("link", root.name)},
                "is the world (a root link named 'world' is URDF's name for it), which the " + base +
                    " base joint cannot move, and it has " +
                    (below.empty() ? std::string("no child joint")
                                   : (below.size() == 1 ? "child joint " : "child joints ") + list),
                "exactly one fixed joint from 'world' to the robot's base link, which the " + base +
                    " root joint then moves (or --base fixed)");
  }

  Diagnostics& diag_;
  const UrdfOptions& options_;
  UrdfScan scan_;
  Where robot_where_;
  bool tree_known_ = true;  // false once a link or joint was dropped: tree checks would mislead
};

// ---- the text --------------------------------------------------------------------------

/// A readable cause for tinyxml2's error codes, with its own detail appended.
std::string xmlProblem(const tinyxml2::XMLDocument& doc) {
  std::string cause;
  switch (doc.ErrorID()) {
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
      cause = "the document is empty";
      break;
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
      cause = "a closing tag does not match the open element";
      break;
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
      cause = "an attribute cannot be read (missing '=' or quotes?)";
      break;
    case tinyxml2::XML_ERROR_PARSING_ELEMENT:
      cause = "an element cannot be read (unclosed tag?)";
      break;
    case tinyxml2::XML_ERROR_PARSING_COMMENT:
      cause = "a comment is not closed";
      break;
    case tinyxml2::XML_ERROR_PARSING_TEXT:
      cause = "text cannot be read";
      break;
    default:
      cause = "the XML cannot be parsed";
      break;
  }
  // ErrorStr() reads "Error=NAME ErrorID=n (0xn) Line number=n[: detail]".
  const std::string str = doc.ErrorStr() != nullptr ? doc.ErrorStr() : "";
  std::string detail = doc.ErrorName();
  if (const auto at = str.find("Line number="); at != std::string::npos)
    if (const auto colon = str.find(": ", at); colon != std::string::npos)
      detail += ", " + str.substr(colon + 2);
  return "malformed XML: " + cause + " (tinyxml2: " + detail + ")";
}

/// Captures console_bridge's messages (liburdfdom prints its errors through it) so that a
/// load prints nothing and a urdfdom complaint can be quoted in the error.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors_.push_back(text);
  }
  [[nodiscard]] bool empty() const { return errors_.empty(); }
  [[nodiscard]] std::string text() const {
    std::string out;
    for (std::size_t i = 0; i < errors_.size(); ++i) out += (i == 0 ? "" : " / ") + errors_[i];
    return out.empty() ? "no reason given" : out;
  }

 private:
  std::vector<std::string> errors_;
};

/// liburdfdom's tree from the same text; the checks above should leave it nothing to reject.
/// urdfdom logs some errors (a <box> without a size) and carries on: those fail the load too.
urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string& xml, const UrdfScan& scan,
                                               Diagnostics& diag) {
  static std::mutex mutex;  // console_bridge's output handler is process-wide
  const std::lock_guard lock(mutex);
  CapturedLog log;
  console_bridge::useOutputHandler(&log);
  urdf::ModelInterfaceSharedPtr model;
  std::string failure;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    failure = e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model || !log.empty())
    diag.error({scan.robot_line, elementLabel("robot", scan.robot_name)},
               std::string(model ? "liburdfdom reports errors: " : "liburdfdom rejected the file: ") +
                   (failure.empty() ? log.text() : failure),
               "a URDF that liburdfdom reads without errors");
  return model;
}

// ---- building --------------------------------------------------------------------------

Transform toTransform(const urdf::Pose& pose) {
  const Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  return {q.normalized().toRotationMatrix(), Vector3(pose.position.x, pose.position.y, pose.position.z)};
}

/// The link's inertia in the link frame: the <inertial> origin is the CoM frame C, and the
/// tensor is about the CoM in C's axes, so Ī_L = R I_C Rᵀ about c = xyz (then shifted).
Inertia linkInertia(const urdf::Link& link) {
  if (!link.inertial) return Inertia::Zero();
  const urdf::Inertial& in = *link.inertial;
  const Transform X_LC = toTransform(in.origin);
  Matrix3 I_C;
  I_C << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Matrix3& R = X_LC.rotation;
  return Inertia::fromCenterOfMass(in.mass, X_LC.translation, R * I_C * R.transpose());
}

JointSpec jointSpec(const urdf::Joint& j, const JointRecord& record) {
  const JointExtensions& x = record.extensions;
  JointSpec spec;
  spec.name = j.name;
  spec.type = j.type == urdf::Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
  spec.placement = toTransform(j.parent_to_joint_origin_transform);
  spec.axis = Vector3(j.axis.x, j.axis.y, j.axis.z);
  if (j.limits) {
    spec.limits.effort = j.limits->effort;
    spec.limits.velocity = j.limits->velocity;
    if (j.type != urdf::Joint::CONTINUOUS) {  // a continuous joint has no position limits
      spec.limits.lower = j.limits->lower;
      spec.limits.upper = j.limits->upper;
    }
  }
  if (j.dynamics) {
    spec.viscous_friction = j.dynamics->damping;
    spec.coulomb_friction = j.dynamics->friction;
  }
  spec.rotor_inertia = x.rotor_inertia;
  spec.gear_ratio = x.gear_ratio;
  spec.armature = x.armature;
  spec.compliance = x.compliance;
  if (record.mimic)
    spec.mimic = MimicSpec{record.mimic->leader, record.mimic->multiplier, record.mimic->offset};
  return spec;
}

/// A moving body of the model being built: the link it is named after, what moves it, and
/// the links welded to it (for messages).
struct BodyRecord {
  int builder_id = 0;
  int link = 0;
  std::string moved_by;  // "joint 'j' (line 7)" or "the floating base joint"
  std::vector<int> welded;
};

std::string bodyDescription(const BodyRecord& b, const UrdfScan& scan) {
  std::string text = "the body of link " + inQuotes(scan.links[b.link].name);
  if (b.welded.empty()) return text;
  constexpr std::size_t kNamed = 4;
  text += " (with the welded link" + std::string(b.welded.size() == 1 ? " " : "s ");
  for (std::size_t k = 0; k < b.welded.size() && k < kNamed; ++k)
    text += (k == 0 ? "" : ", ") + inQuotes(scan.links[b.welded[k]].name);
  if (b.welded.size() > kNamed) text += " and " + std::to_string(b.welded.size() - kNamed) + " more";
  return text + ")";
}

/// Repairs (when the options ask) and checks one merged moving body. A rigid body has a mass
/// > 0 and an inertia about its CoM that is positive definite with principal moments obeying
/// the triangle inequality (each is an integral of r² minus one squared coordinate).
void checkBody(const BodyRecord& b, ModelBuilder& builder, const UrdfScan& scan, const UrdfOptions& o,
               Diagnostics& diag) {
  // Messages point at the body's own link: its <inertia> for the tensor, its <inertial> for the mass.
  const LinkRecord& link = scan.links[b.link];
  const Where mass_where{link.inertial_line > 0 ? link.inertial_line : link.line,
                         elementLabel("link", link.name)};
  const Where where{link.inertia_line > 0 ? link.inertia_line : mass_where.line, mass_where.element};
  const Inertia& I = builder.bodyInertia(b.builder_id);
  double mass = I.mass;
  const Vector3 c = I.centerOfMass();  // the body origin when massless
  const Eigen::SelfAdjointEigenSolver<Matrix3> eigen(I.rotationalAboutCenterOfMass());
  Vector3 moments = eigen.eigenvalues();  // ascending
  bool repaired = false;
  if (o.min_mass > 0.0 && mass < o.min_mass) {
    mass = o.min_mass;
    repaired = true;
  }
  for (int k = 0; k < 3; ++k)
    if (o.min_inertia > 0.0 && moments[k] < o.min_inertia) {
      moments[k] = o.min_inertia;
      repaired = true;
    }
  // Relative slack for rounding: a flat plate has I_zz = I_xx + I_yy exactly.
  constexpr double kTolerance = 1e-9;
  const auto breaks_triangle = [&](const Vector3& m) {
    return m[2] > m[0] + m[1] + kTolerance * (m[0] + m[1] + m[2]);
  };
  if (o.balance_inertia && breaks_triangle(moments)) {
    moments.setConstant(moments.mean());
    repaired = true;
  }
  if (repaired) {  // in the same principal axes (columns of V, paired with `moments`)
    const Matrix3& V = eigen.eigenvectors();
    builder.setBodyInertia(b.builder_id,
                           Inertia::fromCenterOfMass(mass, c, V * moments.asDiagonal() * V.transpose()));
    std::sort(moments.begin(), moments.end());
  }

  const std::string body = bodyDescription(b, scan);
  if (!(mass > 0.0)) {
    diag.error(mass_where, body + " has no mass, but " + b.moved_by + " moves it",
               "a mass > 0 kg in the <inertial> of this link or of a link welded to it (or "
               "UrdfOptions::min_mass, the least mass a moving body gets)");
    return;
  }
  const std::string shown = formatNumber(moments[0]) + ", " + formatNumber(moments[1]) + ", " +
                            formatNumber(moments[2]) + " kg m^2";
  if (!(moments[0] > 0.0)) {
    diag.error(where,
               body +
                   " has an inertia about its centre of mass that is not positive definite (principal "
                   "moments " +
                   shown + "), but " + b.moved_by + " moves it",
               "every principal moment > 0 (or UrdfOptions::min_inertia, the least principal moment a "
               "moving body gets)");
    return;
  }
  if (breaks_triangle(moments))
    diag.error(where,
               body + " has principal moments " + shown +
                   " about its centre of mass that violate the triangle inequality (" +
                   formatNumber(moments[2]) + " > " + formatNumber(moments[0]) + " + " +
                   formatNumber(moments[1]) + ")",
               "each principal moment <= the sum of the other two (or UrdfOptions::balance_inertia, which "
               "replaces such moments by their mean)");
}

Model buildModel(const urdf::ModelInterface& urdf_model, const UrdfScan& scan, const UrdfOptions& options,
                 Diagnostics& diag) {
  const Where robot{scan.robot_line, elementLabel("robot", scan.robot_name)};
  const auto fail = [&](const std::string& problem) {
    diag.error(robot, problem, "");
    throw UrdfError(diag.text());
  };
  const urdf::LinkConstSharedPtr root = urdf_model.getRoot();
  const std::string& root_name = scan.links[scan.root].name;
  if (!root || root->name != root_name)
    fail("liburdfdom found root link " + inQuotes(root ? root->name : "") + ", the checks found " +
         inQuotes(root_name));
  const auto urdfLink = [&](int l) -> const urdf::Link& {
    const urdf::LinkConstSharedPtr link = urdf_model.getLink(scan.links[l].name);
    if (!link) fail("liburdfdom lost link " + inQuotes(scan.links[l].name));
    return *link;
  };
  const auto urdfJoint = [&](int j) -> const urdf::Joint& {
    const urdf::JointConstSharedPtr joint = urdf_model.getJoint(scan.joints[j].name);
    if (!joint) fail("liburdfdom lost joint " + inQuotes(scan.joints[j].name));
    return *joint;
  };

  ModelBuilder builder(scan.robot_name);
  std::vector<BodyRecord> bodies;
  std::vector<int> body_of = {-1};  // builder id → index in `bodies`, −1 for the world
  // Depth first, children in the order their joints appear in the file (urdfdom keeps them
  // sorted by name), so that q follows the file. An explicit stack of (joint, parent builder
  // id), not recursion: a 20 000-link chain would overflow the call stack.
  std::vector<std::pair<int, int>> stack;
  const auto pushChildren = [&](int link, int id) {
    const std::vector<int>& joints = scan.child_joints[link];
    for (auto j = joints.rbegin(); j != joints.rend(); ++j) stack.emplace_back(*j, id);
  };
  try {
    if (options.root == RootJoint::Fixed) {
      int root_id = 0;  // a root link named "world" is the world
      if (!scan.world_root) {
        root_id = builder.addFixedBody(root->name, 0, Transform::Identity(), linkInertia(*root));
        body_of.push_back(-1);
      }
      pushChildren(scan.root, root_id);
    } else {
      JointSpec spec;
      spec.name = "root";
      spec.type = options.root == RootJoint::Planar ? JointType::Planar : JointType::FreeFlyer;
      if (scan.base_joint >= 0)  // world ─fixed→ base: the base starts where the file puts it
        spec.placement = toTransform(urdfJoint(scan.base_joint).parent_to_joint_origin_transform);
      const urdf::Link& base = urdfLink(scan.base);
      body_of.push_back(0);
      bodies.push_back({builder.addBody(base.name, 0, spec, linkInertia(base)),
                        scan.base,
                        "the " + std::string(toString(options.root)) + " base joint",
                        {}});
      pushChildren(scan.base, bodies.back().builder_id);
    }
    while (!stack.empty()) {
      const auto [ji, parent_id] = stack.back();
      stack.pop_back();
      const JointRecord& record = scan.joints[ji];
      const urdf::Joint& j = urdfJoint(ji);
      const int child = scan.link_index.at(record.child);
      const urdf::Link& child_link = urdfLink(child);
      int child_id = 0;
      switch (j.type) {
        case urdf::Joint::FIXED: {
          child_id =
              builder.addFixedBody(child_link.name, parent_id,
                                   toTransform(j.parent_to_joint_origin_transform), linkInertia(child_link));
          const int owner = body_of[parent_id];
          body_of.push_back(owner);
          if (owner >= 0) bodies[owner].welded.push_back(child);
          break;
        }
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::PRISMATIC:
          child_id =
              builder.addBody(child_link.name, parent_id, jointSpec(j, record), linkInertia(child_link));
          body_of.push_back(static_cast<int>(bodies.size()));
          bodies.push_back({child_id,
                            child,
                            "joint " + inQuotes(record.name) + " (line " + std::to_string(record.line) + ")",
                            {}});
          break;
        default:
          fail("joint " + inQuotes(j.name) + " has a type the checks should have rejected");
      }
      pushChildren(child, child_id);
    }
    for (const BodyRecord& b : bodies) checkBody(b, builder, scan, options, diag);
    if (!diag.empty()) throw UrdfError(diag.text());
    return builder.build();
  } catch (const ModelError& e) {
    fail(std::string("the model cannot be built: ") + e.what());
  }
  return Model{};  // not reached: fail() throws
}

/// urdfdom's links own their children: dropping a long chain would recurse once per link,
/// deep enough to overflow the stack. Cutting the links first leaves the map the only owner.
void releaseFlat(urdf::ModelInterface& model) {
  for (auto& [name, link] : model.links_) link->child_links.clear();
}

}  // namespace

namespace {

std::string sizeProblem(std::uintmax_t bytes) {
  return "is " + std::to_string(bytes >> 20U) + " MiB; expected a URDF of at most " +
         std::to_string(kMaxUrdfBytes >> 20U) + " MiB (kMaxUrdfBytes)";
}

}  // namespace

Model loadUrdfString(const std::string& xml, const UrdfOptions& options, const std::string& source) {
  Diagnostics diag(source);
  for (const auto& [name, value] :
       {std::pair{"min_mass", options.min_mass}, {"min_inertia", options.min_inertia}})
    if (!(value >= 0.0 && std::isfinite(value)))
      throw UrdfError(source + ": UrdfOptions::" + name + " is " + formatNumber(value) +
                      "; expected a finite value >= 0");
  if (xml.size() > kMaxUrdfBytes) throw UrdfError(source + ": " + sizeProblem(xml.size()));
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    diag.error({doc.ErrorLineNum(), ""}, xmlProblem(doc), "well-formed XML");
    throw UrdfError(diag.text());
  }
  const XMLElement* robot = doc.RootElement();
  if (robot == nullptr || std::string_view(robot->Name()) != "robot") {
    const int line = robot != nullptr ? robot->GetLineNum() : 1;
    const std::string found = robot != nullptr ? "<" + std::string(robot->Name()) + ">" : "nothing";
    diag.error({line, robot != nullptr ? found : ""}, "no <robot>: the root element is " + found,
               "a URDF whose root element is <robot name=\"...\">");
    throw UrdfError(diag.text());
  }

  UrdfScan scan = UrdfScanner(diag, options).scan(*robot);
  if (!diag.empty()) throw UrdfError(diag.text());
  const urdf::ModelInterfaceSharedPtr urdf_model = parseWithUrdfdom(xml, scan, diag);
  if (urdf_model) releaseFlat(*urdf_model);
  if (!diag.empty()) throw UrdfError(diag.text());
  return buildModel(*urdf_model, scan, options, diag);
}

Model loadUrdf(const std::string& path, const UrdfOptions& options) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw UrdfError(path + ": cannot open file (it is a directory)");
  if (const std::uintmax_t bytes = std::filesystem::file_size(path, ec); !ec && bytes > kMaxUrdfBytes)
    throw UrdfError(path + ": " + sizeProblem(bytes));  // before reading it
  std::ifstream file(path, std::ios::binary);
  if (!file) throw UrdfError(path + ": cannot open file");
  std::string text{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
  if (file.bad()) throw UrdfError(path + ": cannot read file");
  return loadUrdfString(text, options, path);
}

RootJoint parseRootJoint(const std::string& text) {
  if (text == "fixed") return RootJoint::Fixed;
  if (text == "planar") return RootJoint::Planar;
  if (text == "floating") return RootJoint::FreeFlyer;
  throw std::invalid_argument("unknown root joint '" + text + "'; expected fixed, planar or floating");
}

const char* toString(RootJoint root) {
  switch (root) {
    case RootJoint::Fixed:
      return "fixed";
    case RootJoint::Planar:
      return "planar";
    case RootJoint::FreeFlyer:
      return "floating";
  }
  return "fixed";
}

}  // namespace freefloat
