// Plant composition at the XML level: each part's links and joints are copied (renamed by its
// prefix) into one <robot>, after the weld or the generated sensor joints that hang its root
// link on an earlier part's link; the text is then loaded as one URDF. Every part is loaded
// alone first, so a broken file is reported in its own words, file and line.
#include "freefloat/io/urdf_compose.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <fstream>
#include <iterator>
#include <unordered_map>
#include <unordered_set>

#include "diagnostics.hpp"
#include "freefloat/io/xml_text.hpp"

namespace freefloat {

UrdfCompositionError::UrdfCompositionError(std::optional<std::size_t> part_index, const std::string& file,
                                           std::string key_name, std::string problem_text,
                                           std::string expected_text)
    : std::runtime_error(
          (part_index ? "part " + std::to_string(*part_index) + " (" + file + "): " : std::string()) +
          (key_name.empty() ? std::string() : key_name + ": ") + problem_text +
          (expected_text.empty() ? std::string() : "; expected " + expected_text)),
      part(part_index),
      key(std::move(key_name)),
      problem(std::move(problem_text)),
      expected(std::move(expected_text)) {}

namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

/// The shortest decimal that reads back as exactly x, so that a generated number loads as the
/// same double as the one the scenario wrote.
struct AxisKind {
  const char* word;
  bool prismatic;
  const char* direction;
};
constexpr std::array<AxisKind, 6> kAxes = {{{"x", true, "1 0 0"},
                                            {"y", true, "0 1 0"},
                                            {"z", true, "0 0 1"},
                                            {"rx", false, "1 0 0"},
                                            {"ry", false, "0 1 0"},
                                            {"rz", false, "0 0 1"}}};

const AxisKind* axisKind(const std::string& word) {
  for (const AxisKind& a : kAxes)
    if (word == a.word) return &a;
  return nullptr;
}

/// Who owns each name so far: the part index, for messages.
struct NameRegistry {
  std::unordered_map<std::string, std::size_t> links, joints;
  std::vector<std::string> link_order;  // for did-you-mean, in the order they came
};

class Composer {
 public:
  Composer(std::span<const UrdfPart> parts, const UrdfOptions& options, std::string robot_name)
      : parts_(parts), options_(options), robot_name_(std::move(robot_name)) {}

  ComposedUrdf compose() {
    if (parts_.empty())
      throw UrdfCompositionError(std::nullopt, "", "", "there are no parts", "at least one URDF");
    robot_ = out_.NewElement("robot");
    robot_->SetAttribute("xmlns:freefloat", "urn:freefloat");
    out_.InsertEndChild(out_.NewDeclaration());
    out_.InsertEndChild(robot_);
    for (std::size_t k = 0; k < parts_.size(); ++k) addPart(k);

    tinyxml2::XMLPrinter printer;
    out_.Print(&printer);
    ComposedUrdf result;
    result.urdf = printer.CStr();
    try {
      result.model = loadUrdfString(result.urdf, options_, "composed plant");
    } catch (const UrdfError& e) {
      throw UrdfCompositionError(std::nullopt, "", "",
                                 std::string("the assembled URDF cannot be loaded: ") + e.what(),
                                 "parts that join into one tree");
    }
    result.sensor_joints = std::move(sensor_joints_);
    return result;
  }

 private:
  [[noreturn]] void fail(std::size_t k, const std::string& key, const std::string& problem,
                         const std::string& expected) const {
    throw UrdfCompositionError(k, parts_[k].urdf.filename().string(), key, problem, expected);
  }

  std::string owner(std::size_t k) const {
    return "part " + std::to_string(k) + " (" + parts_[k].urdf.filename().string() + ")";
  }

  void addPart(std::size_t k) {
    const UrdfPart& part = parts_[k];
    // Alone, the first part has the plant's root joint; a later one hangs on a link, so fixed.
    try {
      (void)loadUrdf(part.urdf.string(), {k == 0 ? options_.root : RootJoint::Fixed});
    } catch (const UrdfError& e) {
      fail(k, "urdf", std::string("cannot be loaded: ") + e.what(), "");  // its own "expected" says what
    }
    std::ifstream file(part.urdf, std::ios::binary);
    const std::string text{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
    XMLDocument doc;
    if (!file || doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS || doc.RootElement() == nullptr)
      fail(k, "urdf", "cannot be read again", "a file that stays put while it is loaded");
    const XMLElement& robot = *doc.RootElement();
    if (k == 0)
      robot_->SetAttribute("name", robot_name_.empty() ? robot.Attribute("name") : robot_name_.c_str());

    // The part's names, with its prefix, and its root link (no joint's child).
    std::vector<std::string> links, joints;
    std::unordered_set<std::string> is_child;
    for (const XMLElement* e = robot.FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
      const std::string_view tag = e->Name();
      if (tag == "link") links.push_back(part.prefix + e->Attribute("name"));
      if (tag == "joint") {
        joints.push_back(part.prefix + e->Attribute("name"));
        is_child.insert(part.prefix + e->FirstChildElement("child")->Attribute("link"));
      }
    }
    std::string root;
    for (const std::string& l : links)
      if (!is_child.contains(l)) root = l;

    if (k == 0) {
      if (!part.parent.empty() || part.sensor)
        fail(k, "attach", "the first part is joined to something",
             "no attach: its root link is the plant's root");
    } else {
      join(k, root, links, joints);
    }
    for (const std::string& l : links) claimLink(k, l, part.prefix.empty() ? "urdf" : "prefix");
    for (const std::string& j : joints) claimJoint(k, j, part.prefix.empty() ? "urdf" : "prefix");

    robot_->InsertEndChild(out_.NewComment((" " + owner(k) + " ").c_str()));
    for (const XMLElement* e = robot.FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
      const std::string_view tag = e->Name();
      if (tag == "material") {
        // Shared colours (the same name in two files) are written once: urdfdom rejects a repeat.
        const char* name = e->Attribute("name");
        if (name != nullptr && !materials_.insert(name).second) continue;
      } else if (tag != "link" && tag != "joint") {
        continue;  // <gazebo>, <transmission>: freefloat does not read them
      }
      auto* copy = e->DeepClone(&out_)->ToElement();
      if (!part.prefix.empty()) renamed(*copy, part.prefix);
      robot_->InsertEndChild(copy);
    }
  }

  static void renamed(XMLElement& e, const std::string& prefix) {
    const std::string_view tag = e.Name();
    if (tag != "link" && tag != "joint") return;
    e.SetAttribute("name", (prefix + e.Attribute("name")).c_str());
    if (tag != "joint") return;
    for (const char* end : {"parent", "child"})
      if (XMLElement* ref = e.FirstChildElement(end))
        ref->SetAttribute("link", (prefix + ref->Attribute("link")).c_str());
    // A <mimic>'s leader is in the same part: it gets the same prefix.
    if (XMLElement* mimic = e.FirstChildElement("mimic");
        mimic != nullptr && mimic->Attribute("joint") != nullptr)
      mimic->SetAttribute("joint", (prefix + mimic->Attribute("joint")).c_str());
  }

  void claimLink(std::size_t k, const std::string& name, const std::string& key) {
    if (const auto it = registry_.links.find(name); it != registry_.links.end())
      fail(k, key, "link " + quotedName(name) + " is also a link of " + owner(it->second),
           "link names unique across the parts (a prefix for one of them)");
    registry_.links.emplace(name, k);
    registry_.link_order.push_back(name);
  }

  void claimJoint(std::size_t k, const std::string& name, const std::string& key) {
    if (const auto it = registry_.joints.find(name); it != registry_.joints.end())
      fail(k, key, "joint " + quotedName(name) + " is also a joint of " + owner(it->second),
           "joint names unique across the parts (a prefix for one of them)");
    registry_.joints.emplace(name, k);
  }

  /// The weld or the sensor chain from the parent link to the part's root link.
  void join(std::size_t k, const std::string& root, const std::vector<std::string>& links,
            const std::vector<std::string>& joints) {
    const UrdfPart& part = parts_[k];
    if (part.parent.empty())
      fail(k, "attach.parent", "no parent link", "the link of an earlier part to join to");
    if (!registry_.links.contains(part.parent))
      fail(k, "attach.parent",
           "no link " + quotedName(part.parent) + " in the earlier parts" +
               io_detail::didYouMean(part.parent, registry_.link_order),
           "a link of an earlier part");
    // A generated name must not collide with the part's own, which are claimed after the join.
    const auto taken_here = [&](const std::string& name) {
      return std::find(links.begin(), links.end(), name) != links.end() ||
             std::find(joints.begin(), joints.end(), name) != joints.end();
    };
    robot_->InsertEndChild(out_.NewComment((" the join of " + owner(k) + " ").c_str()));
    if (!part.sensor) {
      const std::string name = part.joint.empty() ? root + "_joint" : part.joint;
      if (taken_here(name))
        fail(k, "attach.joint", "joint name " + quotedName(name) + " is also in " + owner(k),
             "a name of its own");
      claimJoint(k, name, "attach.joint");
      robot_->InsertEndChild(jointElement(name, "fixed", part.parent, root, part.xyz, part.rpy));
      return;
    }
    const SensorJointsSpec& s = *part.sensor;
    if (sensor_part_)
      fail(k, "attach.sensor", "a second sensor (" + owner(*sensor_part_) + " has one)",
           "at most one sensor in a plant");
    sensor_part_ = k;
    const std::size_t n = s.axes.size();
    if (n != 3 && n != 6)
      fail(k, "attach.sensor.axes", "has " + std::to_string(n) + (n == 1 ? " axis" : " axes"),
           "3 axes (planar: x, y, rz) or 6 (x, y, z and rx, ry, rz in any order)");
    for (std::size_t a = 0; a < n; ++a) {
      if (axisKind(s.axes[a]) == nullptr)
        fail(k, "attach.sensor.axes", "unknown axis " + quotedName(s.axes[a]), "x, y, z, rx, ry or rz");
      if (std::find(s.axes.begin(), s.axes.begin() + static_cast<std::ptrdiff_t>(a), s.axes[a]) !=
          s.axes.begin() + static_cast<std::ptrdiff_t>(a))
        fail(k, "attach.sensor.axes", "axis " + quotedName(s.axes[a]) + " is listed twice", "each axis once");
    }
    for (const auto& [key, values] : {std::pair{"stiffness", &s.stiffness}, std::pair{"damping", &s.damping},
                                      std::pair{"deflection", &s.deflection}, std::pair{"load", &s.load},
                                      std::pair{"velocity", &s.velocity}})
      if (values->size() != n)
        fail(k, std::string("attach.sensor.") + key,
             "has " + std::to_string(values->size()) + " values for " + std::to_string(n) + " axes",
             "one value per axis, in the order of axes");

    if (!(s.body_mass > 0.0))
      fail(k, "attach.sensor.body.mass", "is " + xmlNumber(s.body_mass) + " kg",
           "a mass > 0 kg for each body between the joints");

    for (std::size_t a = 0; a < n; ++a) {
      const AxisKind& axis = *axisKind(s.axes[a]);
      const std::string name = s.name + "_" + axis.word;
      const std::string parent = a == 0 ? part.parent : s.name + "_link_" + s.axes[a - 1];
      const std::string child = a + 1 == n ? root : s.name + "_link_" + axis.word;
      for (const std::string* generated : {&name, &child}) {
        if (generated == &child && a + 1 == n) break;  // the part's own root link
        if (taken_here(*generated))
          fail(k, "attach.sensor.name",
               "generated name " + quotedName(*generated) + " is also in " + owner(k),
               "a sensor name whose joints and bodies are named apart from the parts'");
      }
      claimJoint(k, name, "attach.sensor.name");
      // Only the first joint is offset: all the sensor's joint frames coincide (frame e, III.69).
      XMLElement* j = jointElement(name, axis.prismatic ? "prismatic" : "revolute", parent, child,
                                   a == 0 ? part.xyz : Vector3::Zero(), a == 0 ? part.rpy : Vector3::Zero());
      j->InsertEndChild(out_.NewElement("axis"))->ToElement()->SetAttribute("xyz", axis.direction);
      XMLElement* limit = j->InsertEndChild(out_.NewElement("limit"))->ToElement();
      limit->SetAttribute("lower", xmlNumber(-s.deflection[a]).c_str());
      limit->SetAttribute("upper", xmlNumber(s.deflection[a]).c_str());
      limit->SetAttribute("effort", xmlNumber(s.load[a]).c_str());
      limit->SetAttribute("velocity", xmlNumber(s.velocity[a]).c_str());
      XMLElement* c = j->InsertEndChild(out_.NewElement("freefloat:compliance"))->ToElement();
      c->SetAttribute("stiffness", xmlNumber(s.stiffness[a]).c_str());
      c->SetAttribute("damping", xmlNumber(s.damping[a]).c_str());
      c->SetAttribute("rest", "0");
      robot_->InsertEndChild(j);
      sensor_joints_.push_back(name);
      if (a + 1 < n) {
        claimLink(k, child, "attach.sensor.name");
        robot_->InsertEndChild(bodyElement(child, s));
      }
    }
  }

  XMLElement* jointElement(const std::string& name, const char* type, const std::string& parent,
                           const std::string& child, const Vector3& xyz, const Vector3& rpy) {
    XMLElement* j = out_.NewElement("joint");
    j->SetAttribute("name", name.c_str());
    j->SetAttribute("type", type);
    j->InsertEndChild(out_.NewElement("parent"))->ToElement()->SetAttribute("link", parent.c_str());
    j->InsertEndChild(out_.NewElement("child"))->ToElement()->SetAttribute("link", child.c_str());
    XMLElement* origin = j->InsertEndChild(out_.NewElement("origin"))->ToElement();
    origin->SetAttribute("xyz", xmlNumbers(xyz).c_str());
    origin->SetAttribute("rpy", xmlNumbers(rpy).c_str());
    return j;
  }

  XMLElement* bodyElement(const std::string& name, const SensorJointsSpec& s) {
    XMLElement* link = out_.NewElement("link");
    link->SetAttribute("name", name.c_str());
    XMLElement* inertial = link->InsertEndChild(out_.NewElement("inertial"))->ToElement();
    XMLElement* origin = inertial->InsertEndChild(out_.NewElement("origin"))->ToElement();
    origin->SetAttribute("xyz", xmlNumbers(s.body_center_of_mass).c_str());
    origin->SetAttribute("rpy", "0 0 0");
    inertial->InsertEndChild(out_.NewElement("mass"))
        ->ToElement()
        ->SetAttribute("value", xmlNumber(s.body_mass).c_str());
    XMLElement* inertia = inertial->InsertEndChild(out_.NewElement("inertia"))->ToElement();
    const Matrix3& I = s.body_inertia;
    inertia->SetAttribute("ixx", xmlNumber(I(0, 0)).c_str());
    inertia->SetAttribute("ixy", xmlNumber(I(0, 1)).c_str());
    inertia->SetAttribute("ixz", xmlNumber(I(0, 2)).c_str());
    inertia->SetAttribute("iyy", xmlNumber(I(1, 1)).c_str());
    inertia->SetAttribute("iyz", xmlNumber(I(1, 2)).c_str());
    inertia->SetAttribute("izz", xmlNumber(I(2, 2)).c_str());
    return link;
  }

  std::span<const UrdfPart> parts_;
  const UrdfOptions& options_;
  std::string robot_name_;
  XMLDocument out_;
  XMLElement* robot_ = nullptr;
  NameRegistry registry_;
  std::unordered_set<std::string> materials_;
  std::optional<std::size_t> sensor_part_;
  std::vector<std::string> sensor_joints_;
};

}  // namespace

ComposedUrdf composeUrdf(std::span<const UrdfPart> parts, const UrdfOptions& options,
                         const std::string& robot_name) {
  return Composer(parts, options, robot_name).compose();
}

}  // namespace freefloat
