#include "importer/teletwin_extension.h"

#include <cmath>
#include <set>
#include <sstream>

#include <tinyxml.h>

#include "importer/urdf_importer.h"

namespace teletwin::importer {
namespace {

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void Fail(const TiXmlElement* e, const std::string& what) const {
    throw ImportError(path_ + ":" + std::to_string(e->Row()) + ": <teletwin> <" + e->Value() + ">: " + what);
  }

  // every attribute is one of `allowed`
  void Only(const TiXmlElement* e, const std::set<std::string>& allowed) const {
    for (const TiXmlAttribute* a = e->FirstAttribute(); a; a = a->Next())
      if (!allowed.count(a->Name())) {
        std::string list;
        for (const auto& s : allowed) list += (list.empty() ? "" : ", ") + s;
        Fail(e, std::string("unknown attribute '") + a->Name() + "' (allowed: " + list + ")");
      }
  }

  std::string Required(const TiXmlElement* e, const char* name) const {
    const char* v = e->Attribute(name);
    if (!v || !*v) Fail(e, std::string("attribute '") + name + "' is required");
    return v;
  }

  // `count` finite numbers (0 = any number >= 1); "" when absent
  std::string Numbers(const TiXmlElement* e, const char* name, int count) const {
    const char* text = e->Attribute(name);
    if (!text) return "";
    std::istringstream tokens(text);
    std::string token;
    int n = 0;
    while (tokens >> token) {
      ++n;
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      if (end == token.c_str() || *end != '\0' || !std::isfinite(v))
        Fail(e, std::string("attribute ") + name + "='" + text + "': '" + token + "' is not a finite number");
    }
    if (n == 0 || (count > 0 && n != count))
      Fail(e, std::string("attribute ") + name + "='" + text + "': expected " +
                  (count > 0 ? std::to_string(count) : std::string("at least one")) + " number(s)");
    return text;
  }

  std::optional<double> Number(const TiXmlElement* e, const char* name, bool positive) const {
    const std::string text = Numbers(e, name, 1);
    if (text.empty()) return std::nullopt;
    const double v = std::stod(text);
    if (positive && !(v > 0)) Fail(e, std::string("attribute ") + name + "='" + text + "' must be positive");
    if (!positive && v < 0 && std::string(name) != "home")
      Fail(e, std::string("attribute ") + name + "='" + text + "' must not be negative");
    return v;
  }

  UrdfExtension Run() {
    UrdfExtension x;
    TiXmlDocument doc(path_);
    if (!doc.LoadFile()) return x;  // CheckUrdfFile reports this
    const TiXmlElement* robot = doc.RootElement();
    if (!robot) return x;
    int blocks = 0;
    for (const TiXmlElement* block = robot->FirstChildElement("teletwin"); block;
         block = block->NextSiblingElement("teletwin")) {
      if (++blocks > 1) Fail(block, "a URDF may have one <teletwin> block");
      Only(block, {});
      for (const TiXmlElement* e = block->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string tag = e->Value();
        if (tag == "joint") {
          Only(e, {"name", "home", "armature", "kp", "max_accel"});
          const std::string name = Required(e, "name");
          if (x.joints.count(name)) Fail(e, "joint '" + name + "' appears twice");
          JointExtension j;
          j.home = Number(e, "home", false);
          j.armature = Number(e, "armature", false);
          j.kp = Number(e, "kp", true);
          j.max_accel = Number(e, "max_accel", true);
          j.line = e->Row();
          x.joints[name] = j;
        } else if (tag == "collision") {
          Only(e, {"name", "condim", "friction", "solref", "solimp"});
          const std::string name = Required(e, "name");
          if (x.collisions.count(name)) Fail(e, "collision '" + name + "' appears twice");
          CollisionExtension c;
          if (const auto v = Number(e, "condim", true)) {
            if (*v != 1 && *v != 3 && *v != 4 && *v != 6) Fail(e, "condim must be 1, 3, 4 or 6");
            c.condim = static_cast<int>(*v);
          }
          c.friction = Numbers(e, "friction", 0);
          c.solref = Numbers(e, "solref", 2);
          c.solimp = Numbers(e, "solimp", 0);
          c.line = e->Row();
          x.collisions[name] = c;
        } else if (tag == "gripper") {
          Only(e, {"joint", "kp"});
          if (!x.gripper_joint.empty()) Fail(e, "only one <gripper>");
          x.gripper_joint = Required(e, "joint");
          x.gripper_kp = Number(e, "kp", true);
          x.gripper_line = e->Row();
        } else if (tag == "tcp") {
          Only(e, {"link"});
          if (!x.tcp_link.empty()) Fail(e, "only one <tcp>");
          x.tcp_link = Required(e, "link");
          x.tcp_line = e->Row();
        } else {
          Fail(e, "unknown element (allowed: joint, collision, gripper, tcp)");
        }
      }
    }
    return x;
  }

 private:
  std::string path_;
};

}  // namespace

UrdfExtension ReadUrdfExtension(const std::string& urdf_path) { return Reader(urdf_path).Run(); }

}  // namespace teletwin::importer
