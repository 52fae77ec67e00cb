#include "importer/urdf_importer.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <unistd.h>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "core/atomic_file.h"
#include "core/types.h"
#include "importer/mesh_io.h"
#include "importer/teletwin_extension.h"
#include "importer/urdf_check.h"
#include "twin/mujoco_model.h"

namespace teletwin::importer {
namespace {

namespace fs = std::filesystem;

// a moving body needs positive mass and inertia in MuJoCo; links without <inertial> get these
constexpr double kMinMass_kg = 1e-3;
constexpr double kMinInertia_kgm2 = 1e-6;
// speed written for a joint whose URDF gives no velocity limit
constexpr double kDefaultSpeed_deg_s = 90.0;
// relative margin by which a repaired principal moment stays below the sum of the other two, so
// that the printed values still pass MuJoCo's strict triangle test
constexpr double kTriangleMargin = 1e-6;

// the tool frame, in order of preference
const std::vector<std::string> kToolLinkNames = {"tool0", "flange", "ee_link", "tcp"};

// collects urdfdom's console_bridge output instead of printing it
class ConsoleCapture : public console_bridge::OutputHandler {
 public:
  ConsoleCapture() { console_bridge::useOutputHandler(this); }
  ~ConsoleCapture() override { console_bridge::restorePreviousOutputHandler(); }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages.push_back(text);
  }
  std::vector<std::string> messages;
};

std::string Num(double v) {
  if (std::abs(v) < 1e-15) v = 0.0;  // no "-0" or 1e-17 noise in the output
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}
std::string Vec(const Vec3& v) { return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z()); }
std::string QuatText(const Mat3& R) {
  Quat q(R);
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1.0;
  return Num(q.w()) + " " + Num(q.x()) + " " + Num(q.y()) + " " + Num(q.z());
}
// pos and quat attributes of a pose (quat omitted when it is the identity)
std::string PoseAttrs(const Pose& X) {
  std::string s = "pos=\"" + Vec(X.translation()) + "\"";
  if (!X.linear().isIdentity(1e-12)) s += " quat=\"" + QuatText(X.linear()) + "\"";
  return s;
}
std::string Esc(const std::string& in) {
  std::string out;
  for (char c : in) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

Pose ToPose(const urdf::Pose& p) {
  Pose X = Pose::Identity();
  X.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  X.linear() = Quat(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return X;
}

// the folder is created; the file is written atomically (core/atomic_file.h)
void AtomicWriteText(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path().empty() ? fs::path(".") : path.parent_path());
  try {
    WriteFileAtomically(path.string(), text);
  } catch (const std::runtime_error& e) {
    throw ImportError(e.what());
  }
}

// one URDF link merged into a MuJoCo body (itself or through fixed joints)
struct MergedLink {
  urdf::LinkConstSharedPtr link;
  Pose X_BodyLink;
};

// one MuJoCo body: a link with a moving joint (or the root) and its fixed descendants
struct BodyNode {
  std::string name;
  Pose X_ParentBody = Pose::Identity();
  urdf::JointConstSharedPtr joint;  // null for the root
  std::vector<MergedLink> links;
  std::vector<BodyNode> children;
};

class Importer {
 public:
  explicit Importer(const ImportOptions& options) : opt_(options) {}

  ImportResult Run() {
    const UrdfCheckReport check = CheckUrdfFile(opt_.urdf_path);
    joint_order_ = check.joint_order;
    ext_ = ReadUrdfExtension(opt_.urdf_path);
    urdf_dir_ = fs::absolute(opt_.urdf_path).parent_path();
    urdf_name_ = fs::path(opt_.urdf_path).filename().string();

    // urdfdom, with its console output captured for the error message
    {
      std::ifstream in(opt_.urdf_path, std::ios::binary);
      std::stringstream text;
      text << in.rdbuf();
      ConsoleCapture capture;
      model_ = urdf::parseURDF(text.str());
      if (!model_) {
        std::string why;
        for (const auto& m : capture.messages) why += (why.empty() ? "" : "; ") + m;
        throw ImportError(opt_.urdf_path + ": urdfdom cannot parse the file: " +
                          (why.empty() ? "no reason given" : why));
      }
      for (const auto& m : capture.messages) result_.warnings.push_back("urdfdom: " + m);
    }

    // output layout
    const fs::path out = fs::absolute(opt_.out_path);
    if (out.extension() != ".xml") throw ImportError("--out '" + opt_.out_path + "' must end in .xml");
    result_.robot_name = out.stem().string();
    result_.model_path = out.string();
    out_dir_ = out.parent_path();
    mesh_rel_dir_ = fs::path("meshes") / result_.robot_name;
    fs::path scene = opt_.scene_path.empty()
                         ? (out_dir_.filename() == "robots"
                                ? out_dir_.parent_path() / "scenes" / (result_.robot_name + "_scene.xml")
                                : out_dir_ / (result_.robot_name + "_scene.xml"))
                         : fs::absolute(opt_.scene_path);
    result_.scene_path = scene.string();

    // body tree
    BodyNode root;
    root.name = "base";
    BuildBody(model_->getRoot(), root, Pose::Identity());
    FindToolLink();
    ResolveExtension();

    // unsupported content in one warning
    std::vector<std::string> lost = check.unsupported;
    for (const auto& [name, material] : model_->materials_)
      if (material && !material->texture_filename.empty())
        lost.push_back("texture '" + material->texture_filename + "' of material '" + name + "'");
    if (!lost.empty()) {
      std::string w = "not carried over from " + urdf_name_ + ": ";
      for (size_t i = 0; i < lost.size(); ++i) w += (i ? "; " : "") + lost[i];
      result_.warnings.push_back(w);
    }

    // materials first (visual geoms refer to them)
    for (const auto& [name, material] : model_->materials_) MaterialName(material);

    // Everything is checked on staged copies beside the targets (hidden names): the meshes in a
    // hidden folder beside meshes/NAME, the model and scene beside theirs. Only a model and scene
    // that MuJoCo loads replace what is at --out, the scene path and meshes/NAME: a failed import
    // leaves all three as they were and removes what it staged.
    const std::string pid = std::to_string(::getpid());
    const std::string tag = ".import-" + pid + ".xml";
    const fs::path staged_model = out_dir_ / ("." + out.filename().string() + tag);
    const fs::path staged_scene = scene.parent_path() / ("." + scene.filename().string() + tag);
    const fs::path final_mesh_rel = mesh_rel_dir_;
    mesh_rel_dir_ = final_mesh_rel.parent_path() / ("." + final_mesh_rel.filename().string() + ".import-" + pid);
    // (a meshes folder this import created is removed again when it stays empty)
    std::error_code exists_ec;
    const fs::path meshes_parent = out_dir_ / final_mesh_rel.parent_path();
    const bool had_meshes_parent = fs::exists(meshes_parent, exists_ec);
    struct RemoveStaged {
      std::vector<fs::path> paths;
      std::vector<fs::path> if_empty;
      ~RemoveStaged() {
        std::error_code ec;
        for (const auto& f : paths) fs::remove_all(f, ec);
        for (const auto& f : if_empty) fs::remove(f, ec);
      }
    } cleanup{{staged_model, staged_scene, out_dir_ / mesh_rel_dir_},
              had_meshes_parent ? std::vector<fs::path>{} : std::vector<fs::path>{meshes_parent}};
    // pass 1 with the effort rule only, then the servos tuned on the inertia MuJoCo computes
    AtomicWriteText(staged_model, Emit(root));
    TuneServos(staged_model, out);
    AtomicWriteText(staged_model, Emit(root));
    AtomicWriteText(staged_scene, SceneXml(staged_model, scene));

    // verify with MuJoCo itself
    const std::pair<fs::path, fs::path> checks[] = {{staged_model, out}, {staged_scene, scene}};
    for (const auto& [file, target] : checks) {
      try {
        ModelPtr m = LoadModel(file.string());
        const int nu = static_cast<int>(result_.arm_joints.size()) + (result_.gripper_joint.empty() ? 0 : 1);
        if (m->nu != nu)
          throw ImportError("MuJoCo loaded " + target.string() + " with " + std::to_string(m->nu) +
                            " actuators, expected " + std::to_string(nu) + "; nothing was written at " + target.string());
      } catch (const MujocoError& e) {
        throw ImportError(NotLoaded(file, target, e.what()));
      }
    }
    // the checked model, now naming the meshes' final folder
    const fs::path staged_meshes = out_dir_ / mesh_rel_dir_;
    mesh_rel_dir_ = final_mesh_rel;
    const std::string model_xml = Emit(root);
    CommitMeshes(staged_meshes, out_dir_ / final_mesh_rel, [&] {
      AtomicWriteText(out, model_xml);
      AtomicWriteText(scene, SceneXml(out, scene));
    });
    for (auto& f : result_.mesh_files) f = (out_dir_ / final_mesh_rel / fs::path(f).filename()).string();
    return result_;
  }

 private:
  // Moves the staged mesh folder to `target` (an earlier import's folder there is set aside under
  // a hidden name first), then runs write_model; if that fails, the earlier folder is put back.
  // Without staged meshes (an import of primitives only) `target` is left alone.
  static void CommitMeshes(const fs::path& staged, const fs::path& target, const std::function<void()>& write_model) {
    std::error_code ec;
    if (!fs::is_directory(staged, ec)) {
      write_model();
      return;
    }
    const fs::path aside = target.parent_path() / ("." + target.filename().string() + ".earlier-" + std::to_string(::getpid()));
    const bool had_earlier = fs::exists(fs::symlink_status(target, ec));
    auto rename = [](const fs::path& from, const fs::path& to, const std::string& what) {
      std::error_code e;
      fs::rename(from, to, e);
      if (e) throw ImportError("cannot move " + what + " '" + from.string() + "' to '" + to.string() + "': " + e.message());
    };
    if (had_earlier) {
      fs::remove_all(aside, ec);
      rename(target, aside, "the earlier meshes");
    }
    try {
      rename(staged, target, "the new meshes");
      write_model();
    } catch (...) {
      fs::remove_all(target, ec);
      if (had_earlier) fs::rename(aside, target, ec);
      throw;
    }
    if (had_earlier) fs::remove_all(aside, ec);
  }

  // the robot document; idempotent, so it can be emitted again after tuning
  std::string Emit(const BodyNode& root) {
    joints_.clear();
    equalities_.clear();
    result_.arm_joints.clear();
    body_of_joint_.clear();
    root_children_.clear();
    for (const BodyNode& child : root.children) root_children_.push_back(child.name);
    std::ostringstream bodies;
    EmitBody(root, bodies, 2);
    return Compose(bodies.str());
  }

  // why the model for `target` cannot be used, in words that name the file and keep MuJoCo's reason
  static std::string NotLoaded(const fs::path& staged, const fs::path& target, std::string why) {
    const std::string prefix = "cannot load model ";
    if (why.rfind(prefix, 0) == 0) why = why.substr(prefix.size());
    // MuJoCo names the staged copy; the user knows the target
    for (size_t at; (at = why.find(staged.string())) != std::string::npos;) why.replace(at, staged.string().size(), target.string());
    // MuJoCo's mesh compiler passes Qhull's own codes (QH6154: a flat or degenerate mesh)
    if (why.find("QH6154") != std::string::npos || why.find("qhull") != std::string::npos || why.find("Qhull") != std::string::npos)
      why += " (a collision mesh is flat or degenerate, so no convex hull exists: use --collision primitives or fix the mesh)";
    return "the model for " + target.string() + " does not load in MuJoCo " + MujocoVersion() + ", so nothing was written there: " + why;
  }

  // kp capped by the joint-space inertia at home, and critical servo damping (see the header)
  void TuneServos(const fs::path& file, const fs::path& target) {
    ModelPtr m;
    try {
      m = LoadModel(file.string());
    } catch (const MujocoError& e) {
      throw ImportError(NotLoaded(file, target, e.what()));
    }
    DataPtr d = MakeData(m.get());
    const int key = mj_name2id(m.get(), mjOBJ_KEY, "home");
    if (key >= 0) mj_resetDataKeyframe(m.get(), d.get(), key);
    mj_forward(m.get(), d.get());
    const double dt = m->opt.timestep;
    for (const auto& name : result_.arm_joints) {
      const int j = mj_name2id(m.get(), mjOBJ_JOINT, name.c_str());
      const int dof = m->jnt_dofadr[j];
      const double M_ii = d->qM[m->dof_Madr[dof]];
      double kp = kp_.at(name);
      const bool explicit_kp = Ext(name).kp.has_value();
      const double kp_max = M_ii * std::pow(kServoMaxOmegaDt / dt, 2);
      if (kp > kp_max) {
        Warn("joint '" + name + "': servo kp " + Num(kp) + " lowered to " + Num(kp_max) +
             " for stability (joint-space inertia " + Num(M_ii) + " at home, timestep " + Num(dt) + " s)");
        kp = kp_max;
      }
      kp_[name] = kp;
      servo_damping_[name] = explicit_kp ? 0.0 : 2.0 * kServoDampingRatio * std::sqrt(kp * M_ii);
    }
    // the gripper by the rule: each of the n fingers feels kp/n, and gets critical damping for it
    if (!result_.gripper_joint.empty() && !ext_.gripper_kp) {
      std::vector<std::string> fingers = {result_.gripper_joint};
      fingers.insert(fingers.end(), result_.gripper_followers.begin(), result_.gripper_followers.end());
      const auto g = model_->getJoint(result_.gripper_joint);
      const double travel = g->limits->upper - g->limits->lower;
      const double kp = g->limits->effort > 0 ? g->limits->effort / travel : kDefaultServoKp;
      for (const auto& name : fingers) {
        const int j = mj_name2id(m.get(), mjOBJ_JOINT, name.c_str());
        const double M_ii = d->qM[m->dof_Madr[m->jnt_dofadr[j]]];
        servo_damping_[name] = 2.0 * kServoDampingRatio * std::sqrt(kp / static_cast<double>(fingers.size()) * M_ii);
      }
    }
  }

  // records a warning once
  void Warn(const std::string& text) {
    if (std::find(result_.warnings.begin(), result_.warnings.end(), text) == result_.warnings.end())
      result_.warnings.push_back(text);
  }

  // ---- tree -----------------------------------------------------------------------------------

  std::vector<urdf::JointSharedPtr> ChildJoints(const urdf::LinkConstSharedPtr& link) const {
    std::vector<urdf::JointSharedPtr> joints = link->child_joints;
    std::sort(joints.begin(), joints.end(), [&](const auto& a, const auto& b) {
      return joint_order_.at(a->name) < joint_order_.at(b->name);
    });
    return joints;
  }

  void BuildBody(const urdf::LinkConstSharedPtr& link, BodyNode& body, const Pose& X_BodyLink) {
    body.links.push_back({link, X_BodyLink});
    for (const auto& joint : ChildJoints(link)) {
      const urdf::LinkConstSharedPtr child = model_->getLink(joint->child_link_name);
      const Pose X_LinkChild = ToPose(joint->parent_to_joint_origin_transform);
      switch (joint->type) {
        case urdf::Joint::FIXED:
          BuildBody(child, body, X_BodyLink * X_LinkChild);
          break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::PRISMATIC: {
          BodyNode node;
          node.name = child->name == "base" ? "base_link_" : child->name;
          if (node.name != child->name)
            Warn("link 'base' is a moving link; its body is named 'base_link_' "
                                       "because 'base' is the root body");
          node.X_ParentBody = X_BodyLink * X_LinkChild;
          node.joint = joint;
          BuildBody(child, node, Pose::Identity());
          body.children.push_back(std::move(node));
          break;
        }
        default:
          throw ImportError(opt_.urdf_path + ": joint '" + joint->name + "' is of type " +
                            (joint->type == urdf::Joint::FLOATING ? "floating" : "planar") +
                            ", which an arm import does not support (use revolute, continuous, "
                            "prismatic or fixed)");
      }
    }
  }

  void FindToolLink() {
    for (const auto& name : kToolLinkNames)
      if (model_->getLink(name)) {
        result_.tool_link = name;
        return;
      }
    // the end of the chain: follow the first child (file order) to a leaf
    urdf::LinkConstSharedPtr link = model_->getRoot();
    while (!link->child_joints.empty()) link = model_->getLink(ChildJoints(link).front()->child_link_name);
    result_.tool_link = link->name;
  }

  // the settings of a joint from the <teletwin> block (empty when it has none)
  const JointExtension& Ext(const std::string& joint) const {
    static const JointExtension kNone;
    const auto it = ext_.joints.find(joint);
    return it == ext_.joints.end() ? kNone : it->second;
  }

  [[noreturn]] void FailAt(int line, const std::string& what) const {
    throw ImportError(opt_.urdf_path + (line > 0 ? ":" + std::to_string(line) : "") + ": " + what);
  }

  // checks the <teletwin> block and the options against the tree; works out the home positions
  void ResolveExtension() {
    for (const auto& [name, j] : ext_.joints) {
      const auto joint = model_->getJoint(name);
      if (!joint) FailAt(j.line, "<teletwin> <joint name='" + name + "'>: no such joint in the URDF");
      if (joint->type == urdf::Joint::FIXED)
        FailAt(j.line, "<teletwin> <joint name='" + name + "'>: a fixed joint has no settings");
      if (joint->mimic && (j.home || j.kp || j.max_accel))
        FailAt(j.line, "<teletwin> <joint name='" + name + "'>: a mimic joint follows its source; only "
                       "armature may be given");
    }
    // gripper: the option wins over the block
    std::string gripper = opt_.gripper_joint.empty() ? ext_.gripper_joint : opt_.gripper_joint;
    const std::string gripper_src = opt_.gripper_joint.empty() ? "<teletwin> <gripper joint='" + gripper + "'>"
                                                               : "--gripper '" + gripper + "'";
    const int gline = opt_.gripper_joint.empty() ? ext_.gripper_line : 0;
    if (!gripper.empty()) {
      const auto joint = model_->getJoint(gripper);
      if (!joint) FailAt(gline, gripper_src + ": no such joint in the URDF");
      if (joint->type != urdf::Joint::PRISMATIC && joint->type != urdf::Joint::REVOLUTE)
        FailAt(gline, gripper_src + ": the gripper joint must be prismatic or revolute");
      if (joint->mimic) FailAt(gline, gripper_src + ": the gripper joint is a mimic joint; name its source");
      if (!joint->limits || !(joint->limits->upper > joint->limits->lower))
        FailAt(gline, gripper_src + ": the gripper joint needs <limit lower upper> (its travel)");
      result_.gripper_joint = gripper;
      result_.gripper_open_m = joint->limits->upper;
      for (const auto& [name, j] : model_->joints_)
        if (j->mimic && j->mimic->joint_name == gripper) result_.gripper_followers.push_back(name);
      std::sort(result_.gripper_followers.begin(), result_.gripper_followers.end(),
                [&](const auto& a, const auto& b) { return joint_order_.at(a) < joint_order_.at(b); });
    }
    // tcp: the option, the block, or a link named `tcp`
    std::string tcp = !opt_.tcp_link.empty() ? opt_.tcp_link : !ext_.tcp_link.empty() ? ext_.tcp_link : "";
    if (!tcp.empty() && !model_->getLink(tcp))
      FailAt(opt_.tcp_link.empty() ? ext_.tcp_line : 0,
             (opt_.tcp_link.empty() ? "<teletwin> <tcp link='" : "--tcp '") + tcp + "': no such link in the URDF");
    if (tcp.empty() && model_->getLink("tcp")) tcp = "tcp";
    result_.tcp_link = tcp;
    // collisions named in the block exist
    std::set<std::string> names;
    for (const auto& [n, link] : model_->links_)
      for (const auto& c : link->collision_array)
        if (c && !c->name.empty()) names.insert(c->name);
    for (const auto& [name, c] : ext_.collisions)
      if (!names.count(name))
        FailAt(c.line, "<teletwin> <collision name='" + name + "'>: no <collision name='" + name + "'> in the URDF");
    // home: the block's value, else zero clamped into the range; mimic joints follow their source
    for (const auto& [name, j] : model_->joints_) {
      if (j->type == urdf::Joint::FIXED || j->mimic) continue;
      const bool limited = j->type != urdf::Joint::CONTINUOUS && j->limits;
      const double lo = limited ? j->limits->lower : 0, hi = limited ? j->limits->upper : 0;
      double h = limited ? std::clamp(0.0, std::min(lo, hi), std::max(lo, hi)) : 0.0;
      if (const auto& e = Ext(name); e.home) {
        h = *e.home;
        if (limited && (h < lo || h > hi))
          FailAt(e.line, "<teletwin> <joint name='" + name + "' home='" + Num(h) + "'>: outside the joint's range [" +
                             Num(lo) + ", " + Num(hi) + "]");
      }
      home_[name] = h;
    }
    for (const auto& [name, j] : model_->joints_)
      if (j->mimic) {
        double v = j->mimic->offset + j->mimic->multiplier * (home_.count(j->mimic->joint_name) ? home_[j->mimic->joint_name] : 0.0);
        if (j->limits && j->type != urdf::Joint::CONTINUOUS) v = std::clamp(v, j->limits->lower, std::max(j->limits->lower, j->limits->upper));
        home_[name] = v;
      }
  }

  // the body's own motion at home: the hand-written teletwin models' convention, so that qpos0
  // is the home pose and a keyframe needs no qpos (MuJoCo 2.2 refuses a key shorter than nq, which
  // would break every scene that adds a free object)
  Pose HomeMotion(const urdf::JointConstSharedPtr& joint) const {
    Pose X = Pose::Identity();
    if (!joint) return X;
    const double h = home_.count(joint->name) ? home_.at(joint->name) : 0.0;
    Vec3 axis(joint->axis.x, joint->axis.y, joint->axis.z);
    if (h == 0.0 || axis.norm() < 1e-9) return X;
    axis.normalize();
    if (joint->type == urdf::Joint::PRISMATIC) X.translation() = h * axis;
    else X.linear() = Eigen::AngleAxisd(h, axis).toRotationMatrix();
    return X;
  }

  // ---- materials and meshes ---------------------------------------------------------------------

  // registers a material and returns its MJCF name ("" for none)
  std::string MaterialName(const urdf::MaterialSharedPtr& material) {
    if (!material) return "";
    const std::string name = result_.robot_name + "_" + (material->name.empty()
                                                             ? "material" + std::to_string(materials_.size())
                                                             : material->name);
    if (!materials_.count(name)) {
      const auto& c = material->color;
      // urdfdom stores colours as float: print them at float precision
      char rgba[96];
      std::snprintf(rgba, sizeof(rgba), "%.6g %.6g %.6g %.6g", c.r, c.g, c.b, c.a);
      materials_[name] = "<material name=\"" + Esc(name) + "\" rgba=\"" + rgba + "\"/>";
    }
    return name;
  }

  fs::path ResolveMesh(const std::string& uri, const std::string& where) const {
    std::vector<fs::path> tried;
    auto found = [&](const fs::path& p) {
      tried.push_back(p);
      return fs::is_regular_file(p);
    };
    if (uri.rfind("package://", 0) == 0) {
      const std::string rest = uri.substr(10);
      const auto slash = rest.find('/');
      const std::string package = rest.substr(0, slash);
      const std::string inner = slash == std::string::npos ? "" : rest.substr(slash + 1);
      std::vector<std::string> dirs = opt_.package_paths;
      if (const char* ros = std::getenv("ROS_PACKAGE_PATH")) {
        std::stringstream list(ros);
        std::string dir;
        while (std::getline(list, dir, ':'))
          if (!dir.empty()) dirs.push_back(dir);
      }
      for (const auto& dir : dirs) {
        if (found(fs::path(dir) / package / inner)) return tried.back();
        if (fs::path(dir).filename() == package && found(fs::path(dir) / inner)) return tried.back();
      }
    } else {
      std::string file = uri.rfind("file://", 0) == 0 ? uri.substr(7) : uri;
      const fs::path p = fs::path(file).is_absolute() ? fs::path(file) : urdf_dir_ / file;
      if (found(p)) return p;
    }
    std::string list;
    for (const auto& t : tried) list += (list.empty() ? "" : ", ") + t.string();
    throw ImportError(opt_.urdf_path + ": " + where + ": mesh '" + uri + "' not found (looked at: " +
                      (list.empty() ? "no package path given; use --package-path or ROS_PACKAGE_PATH" : list) + ")");
  }

  struct MeshAsset {
    std::string name;
    std::string file;  // its file name in the meshes folder
    TriMesh mesh;
    bool written = false;
  };

  // writes the mesh file and its <mesh> asset the first time a geom refers to it
  void WriteMesh(MeshAsset& asset) {
    if (asset.written) return;
    const bool obj = asset.mesh.faces.size() > 200000;  // MuJoCo's STL face limit
    asset.file = asset.name + (obj ? ".obj" : ".stl");
    const fs::path path = out_dir_ / mesh_rel_dir_ / asset.file;
    if (obj) WriteObj(asset.mesh, path.string());
    else WriteBinaryStl(asset.mesh, path.string());
    result_.mesh_files.push_back(path.string());
    mesh_assets_.emplace_back(asset.name, asset.file);
    asset.written = true;
  }

  // loads (once per file and scale) and writes a mesh; returns its asset
  MeshAsset& Mesh(const urdf::Mesh& geometry, const std::string& where) {
    const fs::path file = ResolveMesh(geometry.filename, where);
    const Vec3 scale(geometry.scale.x, geometry.scale.y, geometry.scale.z);
    const std::string key = file.string() + "|" + Vec(scale);
    if (auto it = meshes_.find(key); it != meshes_.end()) return it->second;
    MeshAsset asset;
    MeshFileInfo info;
    try {
      asset.mesh = LoadMeshFile(file.string(), scale, &info);
    } catch (const std::exception& e) {
      throw ImportError(opt_.urdf_path + ": " + where + ": " + e.what());
    }
    asset.name = result_.robot_name + "_mesh" + std::to_string(meshes_.size()) + "_" + file.stem().string();
    return meshes_.emplace(key, std::move(asset)).first->second;
  }

  // ---- geoms -------------------------------------------------------------------------------------

  // one geom element; visual geoms do not collide, collision geoms are not drawn by default
  std::string Geom(const urdf::GeometrySharedPtr& geometry, const Pose& X_BodyGeom, bool visual,
                   const std::string& name, const std::string& material, const std::string& where) {
    std::string type_attrs;
    Pose X = X_BodyGeom;
    switch (geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*geometry);
        type_attrs = "type=\"box\" size=\"" + Vec(0.5 * Vec3(b.dim.x, b.dim.y, b.dim.z)) + "\"";
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(*geometry);
        type_attrs = "type=\"cylinder\" size=\"" + Num(c.radius) + " " + Num(0.5 * c.length) + "\"";
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& s = static_cast<const urdf::Sphere&>(*geometry);
        type_attrs = "type=\"sphere\" size=\"" + Num(s.radius) + "\"";
        break;
      }
      case urdf::Geometry::MESH: {
        MeshAsset& asset = Mesh(static_cast<const urdf::Mesh&>(*geometry), where);
        if (visual || opt_.collision == CollisionMode::kHull) {
          WriteMesh(asset);
          type_attrs = "type=\"mesh\" mesh=\"" + Esc(asset.name) + "\"";
        } else {
          const FittedPrimitive p = FitPrimitive(asset.mesh);
          X = X_BodyGeom * p.X_MeshPrim;
          switch (p.kind) {
            case FittedPrimitive::Kind::kBox:
              type_attrs = "type=\"box\" size=\"" + Vec(p.half_extents_m) + "\"";
              break;
            case FittedPrimitive::Kind::kCapsule:
              type_attrs = "type=\"capsule\" size=\"" + Num(p.half_extents_m.x()) + " " +
                           Num(p.half_extents_m.y()) + "\"";
              break;
            case FittedPrimitive::Kind::kSphere:
              type_attrs = "type=\"sphere\" size=\"" + Num(p.half_extents_m.x()) + "\"";
              break;
          }
        }
        break;
      }
    }
    std::string s = "<geom name=\"" + Esc(name) + "\" " + type_attrs + " " + PoseAttrs(X);
    if (visual) {
      s += " contype=\"0\" conaffinity=\"0\" group=\"2\"";
      if (!material.empty()) s += " material=\"" + Esc(material) + "\"";
    } else {
      s += " group=\"3\" rgba=\"0.5 0.6 0.7 0.4\"";
    }
    return s + "/>";
  }

  // ---- inertia -----------------------------------------------------------------------------------

  // the merged inertial element of a body, or "" for a massless fixed body
  std::string Inertial(const BodyNode& body) {
    double mass = 0.0;
    Vec3 weighted = Vec3::Zero();
    struct Part { double m; Vec3 c; Mat3 I; };
    std::vector<Part> parts;
    for (const auto& [link, X_BodyLink] : body.links) {
      if (!link->inertial) continue;
      const auto& in = *link->inertial;
      const Pose X_BodyInertial = X_BodyLink * ToPose(in.origin);
      Mat3 I_link;
      I_link << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      // inertia about the centre of mass, rotated into the body frame: R I R^T
      const Mat3 R = X_BodyInertial.linear();
      parts.push_back({in.mass, X_BodyInertial.translation(), R * I_link * R.transpose()});
      mass += in.mass;
      weighted += in.mass * X_BodyInertial.translation();
    }
    if (mass <= 0.0) {
      if (!body.joint) return "";
      Warn("link '" + body.links.front().link->name + "' has no mass; given " +
                                 Num(kMinMass_kg) + " kg so that MuJoCo can move it");
      return "<inertial pos=\"0 0 0\" mass=\"" + Num(kMinMass_kg) + "\" diaginertia=\"" +
             Vec(Vec3::Constant(kMinInertia_kgm2)) + "\"/>";
    }
    const Vec3 com = weighted / mass;
    // parallel-axis theorem onto the common centre of mass
    Mat3 I = Mat3::Zero();
    for (const Part& p : parts) {
      const Vec3 d = p.c - com;
      I += p.I + p.m * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
    }
    Eigen::SelfAdjointEigenSolver<Mat3> eig(I);
    Vec3 moments = eig.eigenvalues();
    Mat3 axes = eig.eigenvectors();
    if (axes.determinant() < 0) axes.col(0) *= -1.0;
    const std::string link_name = body.links.front().link->name;
    for (int k = 0; k < 3; ++k)
      if (moments[k] < kMinInertia_kgm2 && body.joint) {
        Warn("link '" + link_name + "': principal moment " + Num(moments[k]) +
                                   " kg m^2 raised to " + Num(kMinInertia_kgm2));
        moments[k] = kMinInertia_kgm2;
      }
    // triangle inequality: the largest moment may not exceed the sum of the two others
    if (moments[2] > (moments[0] + moments[1]) * (1.0 - kTriangleMargin)) {
      if (moments[2] > moments[0] + moments[1])
        Warn("link '" + link_name + "': principal moments " + Vec(moments) +
                                   " kg m^2 break the triangle inequality; the largest is set to " +
                                   Num((moments[0] + moments[1]) * (1.0 - kTriangleMargin)));
      moments[2] = (moments[0] + moments[1]) * (1.0 - kTriangleMargin);
    }
    return "<inertial pos=\"" + Vec(com) + "\" quat=\"" + QuatText(axes) + "\" mass=\"" + Num(mass) +
           "\" diaginertia=\"" + Vec(moments) + "\"/>";
  }

  // ---- bodies ------------------------------------------------------------------------------------

  void EmitBody(const BodyNode& body, std::ostringstream& out, int depth) {
    const std::string pad(static_cast<size_t>(depth) * 2, ' ');
    const std::string in = pad + "  ";
    out << pad << "<body name=\"" << Esc(body.name) << "\" " << PoseAttrs(body.X_ParentBody * HomeMotion(body.joint))
        << ">\n";
    if (body.joint) body_of_joint_[body.joint->name] = body.name;
    if (const std::string inertial = Inertial(body); !inertial.empty()) out << in << inertial << "\n";
    if (body.joint) EmitJoint(*body.joint, out, in);
    for (const auto& [link, X_BodyLink] : body.links) {
      for (size_t i = 0; i < link->visual_array.size(); ++i) {
        const auto& v = *link->visual_array[i];
        if (!v.geometry) continue;
        const std::string where = "link '" + link->name + "' <visual> " + std::to_string(i);
        out << in << Geom(v.geometry, X_BodyLink * ToPose(v.origin), true,
                          link->name + "_visual" + std::to_string(i), MaterialName(v.material), where)
            << "\n";
      }
      for (size_t i = 0; i < link->collision_array.size(); ++i) {
        const auto& c = *link->collision_array[i];
        if (!c.geometry) continue;
        const std::string where = "link '" + link->name + "' <collision> " + std::to_string(i);
        std::string geom = Geom(c.geometry, X_BodyLink * ToPose(c.origin), false,
                                c.name.empty() ? link->name + "_collision" + std::to_string(i) : c.name, "", where);
        if (const auto it = ext_.collisions.find(c.name); !c.name.empty() && it != ext_.collisions.end()) {
          std::string attrs;
          if (it->second.condim) attrs += " condim=\"" + std::to_string(*it->second.condim) + "\"";
          if (!it->second.friction.empty()) attrs += " friction=\"" + it->second.friction + "\"";
          if (!it->second.solref.empty()) attrs += " solref=\"" + it->second.solref + "\"";
          if (!it->second.solimp.empty()) attrs += " solimp=\"" + it->second.solimp + "\"";
          geom.insert(geom.size() - 2, attrs);
        }
        out << in << geom << "\n";
      }
      // a site at every link origin, and `flange` at the tool frame
      std::string site = link->name;
      if (site == "tcp" && result_.tcp_link != "tcp") {
        site = "tcp_link";
        Warn("the site of link 'tcp' is named 'tcp_link'; 'tcp' marks the TCP at link '" + result_.tcp_link + "'");
      }
      if (site == "flange" && result_.tool_link != "flange") {
        site = "flange_link";
        Warn("the site of link 'flange' is named 'flange_link'; 'flange' marks "
                                   "the tool frame at link '" + result_.tool_link + "'");
      }
      out << in << "<site name=\"" << Esc(site) << "\" " << PoseAttrs(X_BodyLink)
          << " size=\"0.005\" group=\"4\"/>\n";
      if (link->name == result_.tool_link && site != "flange")
        out << in << "<site name=\"flange\" " << PoseAttrs(X_BodyLink) << " size=\"0.01\" group=\"4\"/>\n";
      if (link->name == result_.tcp_link && site != "tcp")
        out << in << "<site name=\"tcp\" " << PoseAttrs(X_BodyLink) << " size=\"0.008\" group=\"4\"/>\n";
    }
    for (const BodyNode& child : body.children) EmitBody(child, out, depth + 1);
    out << pad << "</body>\n";
  }

  void EmitJoint(const urdf::Joint& j, std::ostringstream& out, const std::string& in) {
    Vec3 axis(j.axis.x, j.axis.y, j.axis.z);
    if (axis.norm() < 1e-9) throw ImportError(opt_.urdf_path + ": joint '" + j.name + "' has a zero <axis>");
    axis.normalize();
    const bool slide = j.type == urdf::Joint::PRISMATIC;
    const bool limited = j.type != urdf::Joint::CONTINUOUS;
    double lo = 0, hi = 0, effort = 0, velocity = 0;
    if (j.limits) {
      lo = j.limits->lower;
      hi = j.limits->upper;
      effort = j.limits->effort;
      velocity = j.limits->velocity;
    }
    if (limited && !(hi > lo))
      throw ImportError(opt_.urdf_path + ": joint '" + j.name + "' <limit lower=\"" + Num(lo) +
                        "\" upper=\"" + Num(hi) + "\">: upper must exceed lower");
    out << in << "<joint name=\"" << Esc(j.name) << "\" type=\"" << (slide ? "slide" : "hinge")
        << "\" axis=\"" << Vec(axis) << "\"";
    if (limited) out << " limited=\"true\" range=\"" << Num(lo) << " " << Num(hi) << "\"";
    else out << " limited=\"false\"";
    if (const double h = home_.count(j.name) ? home_.at(j.name) : 0.0; h != 0.0) out << " ref=\"" << Num(h) << "\"";
    if (const auto& e = Ext(j.name); e.armature && *e.armature > 0) out << " armature=\"" << Num(*e.armature) << "\"";
    const double damping = (j.dynamics ? j.dynamics->damping : 0.0) +
                           (servo_damping_.count(j.name) ? servo_damping_.at(j.name) : 0.0);
    if (damping != 0) out << " damping=\"" << Num(damping) << "\"";
    if (j.dynamics && j.dynamics->friction != 0) out << " frictionloss=\"" << Num(j.dynamics->friction) << "\"";
    out << "/>\n";

    JointInfo info{j.name, limited, lo, hi, effort, velocity, slide, j.mimic};
    joints_.push_back(info);
    if (j.mimic) {
      // MuJoCo's joint equality acts on qpos - qpos0 of both joints: q1 - r1 = c0 + c1 (q2 - r2),
      // so the URDF's q1 = offset + multiplier q2 becomes c0 = offset + multiplier r2 - r1
      const double r1 = home_.count(j.name) ? home_.at(j.name) : 0.0;
      const double r2 = home_.count(j.mimic->joint_name) ? home_.at(j.mimic->joint_name) : 0.0;
      equalities_.push_back("<joint name=\"mimic_" + Esc(j.name) + "\" joint1=\"" + Esc(j.name) +
                            "\" joint2=\"" + Esc(j.mimic->joint_name) + "\" polycoef=\"" +
                            Num(j.mimic->offset + j.mimic->multiplier * r2 - r1) + " " + Num(j.mimic->multiplier) +
                            " 0 0 0\" solref=\"" + kMimicSolref + "\" solimp=\"" + kMimicSolimp + "\"/>");
    } else if (j.name == result_.gripper_joint) {
      // driven by actuator `gripper`, not an arm joint
    } else {
      result_.arm_joints.push_back(j.name);
    }
  }

  // ---- documents ---------------------------------------------------------------------------------

  std::string Compose(const std::string& bodies) {
    std::ostringstream x;
    x << "<!-- " << result_.robot_name << ": imported by `teletwin import` from " << urdf_name_
      << ". Regenerate rather than edit. -->\n";
    x << "<mujoco model=\"" << Esc(result_.robot_name) << "\">\n";
    x << "  <compiler angle=\"radian\" autolimits=\"true\"/>\n";
    // the hand-written teletwin robots' options: with pyramidal cones and impratio 1 a squeezed
    // light object creeps out of the pads at mm/s; scenarios may override the time step
    x << "  <option timestep=\"0.001\" cone=\"elliptic\" impratio=\"10\"/>\n";

    // metadata, per arm joint in chain order
    std::string names, speeds, accels;
    std::map<std::string, const JointInfo*> by_name;
    for (const auto& j : joints_) by_name[j.name] = &j;
    for (const auto& name : result_.arm_joints) {
      const JointInfo& j = *by_name[name];
      double speed = j.slide ? j.velocity * 1000.0 : RadToDeg(j.velocity);
      if (!(speed > 0)) {
        Warn("joint '" + name + "' has no velocity limit; teletwin uses " +
                                   Num(kDefaultSpeed_deg_s) + " deg/s");
        speed = kDefaultSpeed_deg_s;
      }
      names += (names.empty() ? "" : " ") + name;
      speeds += (speeds.empty() ? "" : " ") + Num(speed);
      const auto& e = Ext(name);
      const double accel = e.max_accel ? (j.slide ? *e.max_accel * 1000.0 : RadToDeg(*e.max_accel))
                                       : kAccelPerSpeed_1_s * speed;
      accels += (accels.empty() ? "" : " ") + Num(accel);
    }
    x << "  <custom>\n"
      << "    <text name=\"teletwin_robot\" data=\"" << Esc(result_.robot_name) << "\"/>\n";
    if (!names.empty())
      x << "    <text name=\"teletwin_arm_joints\" data=\"" << Esc(names) << "\"/>\n"
        << "    <numeric name=\"teletwin_max_speed_deg_s\" data=\"" << speeds << "\"/>\n"
        << "    <numeric name=\"teletwin_max_accel_deg_s2\" data=\"" << accels << "\"/>\n";
    if (!result_.gripper_joint.empty())
      x << "    <numeric name=\"teletwin_gripper_open_m\" data=\"" << Num(result_.gripper_open_m) << "\"/>\n";
    x << "    <text name=\"teletwin_maker\" data=\"imported from " << Esc(urdf_name_) << "\"/>\n"
      << "    <text name=\"teletwin_tool_link\" data=\"" << Esc(result_.tool_link) << "\"/>\n"
      << "  </custom>\n";

    x << "  <asset>\n";
    for (const auto& [name, m] : materials_) x << "    " << m << "\n";
    // the meshes' folder is the staged one while MuJoCo checks the model, the final one after
    for (const auto& [name, file] : mesh_assets_)
      x << "    <mesh name=\"" << Esc(name) << "\" file=\"" << Esc((mesh_rel_dir_ / file).generic_string()) << "\"/>\n";
    x << "  </asset>\n";
    x << "  <worldbody>\n" << bodies << "  </worldbody>\n";
    // contacts: a body welded to the world is not filtered against its children by MuJoCo's
    // parent rule, and the fingers touch each other when closed
    std::vector<std::string> excludes;
    for (const auto& child : root_children_)
      excludes.push_back("<exclude body1=\"base\" body2=\"" + Esc(child) + "\"/>");
    if (!result_.gripper_joint.empty()) {
      std::vector<std::string> fingers = {body_of_joint_.at(result_.gripper_joint)};
      for (const auto& f : result_.gripper_followers) fingers.push_back(body_of_joint_.at(f));
      for (size_t a = 0; a < fingers.size(); ++a)
        for (size_t b = a + 1; b < fingers.size(); ++b)
          if (fingers[a] != fingers[b])
            excludes.push_back("<exclude body1=\"" + Esc(fingers[a]) + "\" body2=\"" + Esc(fingers[b]) + "\"/>");
    }
    if (!excludes.empty()) {
      x << "  <contact>\n";
      for (const auto& e : excludes) x << "    " << e << "\n";
      x << "  </contact>\n";
    }
    if (!equalities_.empty()) {
      x << "  <equality>\n";
      for (const auto& e : equalities_) x << "    " << e << "\n";
      x << "  </equality>\n";
    }
    const JointInfo* gripper = result_.gripper_joint.empty() ? nullptr : by_name.at(result_.gripper_joint);
    if (gripper && !result_.gripper_followers.empty()) {
      // the mean finger position: the servo puts an equal share of its force on each finger
      const double n = 1.0 + static_cast<double>(result_.gripper_followers.size());
      x << "  <tendon>\n    <fixed name=\"gripper\">\n"
        << "      <joint joint=\"" << Esc(gripper->name) << "\" coef=\"" << Num(1.0 / n) << "\"/>\n";
      for (const auto& f : result_.gripper_followers)
        x << "      <joint joint=\"" << Esc(f) << "\" coef=\"" << Num(1.0 / (n * by_name.at(f)->mimic->multiplier))
          << "\"/>\n";
      x << "    </fixed>\n  </tendon>\n";
    }
    if (!result_.arm_joints.empty()) {
      x << "  <!-- position servos: kp = effort / " << Num(kServoFullEffortError_rad)
        << " (full effort at that error) capped at M_ii (" << Num(kServoMaxOmegaDt)
      << " / timestep)^2, critical damping added to the joint damping (a kp from the URDF's <teletwin> block: "
           "capped, no damping added), forcerange = +-effort -->\n  <actuator>\n";
      for (const auto& name : result_.arm_joints) {
        const JointInfo& j = *by_name[name];
        if (!kp_.count(name) && Ext(name).kp) {
          kp_[name] = *Ext(name).kp;
        } else if (!kp_.count(name)) {
          kp_[name] = j.effort > 0 ? j.effort / kServoFullEffortError_rad : kDefaultServoKp;
          if (!(j.effort > 0))
            Warn("joint '" + name + "' has no effort limit; servo kp " + Num(kDefaultServoKp) + " and no force limit");
        }
        const double kp = kp_.at(name);
        x << "    <position name=\"" << Esc(name) << "\" joint=\"" << Esc(name) << "\" kp=\"" << Num(kp) << "\"";
        if (j.limited) x << " ctrllimited=\"true\" ctrlrange=\"" << Num(j.lower) << " " << Num(j.upper) << "\"";
        if (j.effort > 0) x << " forcelimited=\"true\" forcerange=\"" << Num(-j.effort) << " " << Num(j.effort) << "\"";
        x << "/>\n";
      }
      if (gripper) {
        const double travel = gripper->upper - gripper->lower;
        const double kp = ext_.gripper_kp ? *ext_.gripper_kp
                                          : (gripper->effort > 0 ? gripper->effort / travel : kDefaultServoKp);
        x << "    <!-- gripper: " << (ext_.gripper_kp ? "kp from <teletwin><gripper>" : "kp = effort / travel")
          << ", ctrl = finger position -->\n";
        x << "    <position name=\"gripper\" "
          << (result_.gripper_followers.empty() ? "joint=\"" + Esc(gripper->name) : std::string("tendon=\"gripper"))
          << "\" kp=\"" << Num(kp) << "\" ctrllimited=\"true\" ctrlrange=\"" << Num(gripper->lower) << " "
          << Num(gripper->upper) << "\"";
        if (gripper->effort > 0)
          x << " forcelimited=\"true\" forcerange=\"" << Num(-gripper->effort) << " " << Num(gripper->effort) << "\"";
        x << "/>\n";
      }
      x << "  </actuator>\n";
    }
    // home: qpos0 through the joints' ref (see HomeMotion); the key holds it with ctrl only
    std::string ctrl;
    for (const auto& name : result_.arm_joints) ctrl += (ctrl.empty() ? "" : " ") + Num(home_.at(name));
    if (gripper) ctrl += (ctrl.empty() ? "" : " ") + Num(home_.at(gripper->name));
    if (!ctrl.empty()) x << "  <keyframe>\n    <key name=\"home\" ctrl=\"" << ctrl << "\"/>\n  </keyframe>\n";
    x << "</mujoco>\n";
    return x.str();
  }

  std::string SceneXml(const fs::path& robot, const fs::path& scene) const {
    const fs::path scene_dir = scene.parent_path();
    const std::string include = fs::relative(robot, scene_dir).generic_string();
    const std::string meshdir = fs::relative(robot.parent_path(), scene_dir).generic_string();
    const std::string n = Esc(result_.robot_name);
    std::ostringstream x;
    x << "<!-- scene for " << n << ": floor and lights around the imported robot -->\n"
      << "<mujoco model=\"" << n << "_scene\">\n"
      << "  <compiler angle=\"radian\" autolimits=\"true\" meshdir=\"" << Esc(meshdir) << "\"/>\n"
      << "  <visual>\n    <headlight diffuse=\"0.6 0.6 0.6\" ambient=\"0.3 0.3 0.3\" specular=\"0 0 0\"/>\n"
      << "  </visual>\n"
      << "  <asset>\n"
      << "    <texture name=\"scene_grid\" type=\"2d\" builtin=\"checker\" rgb1=\"0.2 0.3 0.4\" "
         "rgb2=\"0.1 0.2 0.3\" width=\"512\" height=\"512\"/>\n"
      << "    <material name=\"scene_grid\" texture=\"scene_grid\" texrepeat=\"4 4\" texuniform=\"true\" "
         "reflectance=\"0.2\"/>\n"
      << "  </asset>\n"
      << "  <worldbody>\n"
      << "    <light name=\"scene_sun\" pos=\"0 0 3\" dir=\"0 0 -1\" directional=\"true\"/>\n"
      << "    <light name=\"scene_fill\" pos=\"1.5 1.5 2\" dir=\"-1 -1 -1.3\"/>\n"
      << "    <geom name=\"scene_floor\" type=\"plane\" size=\"0 0 0.05\" material=\"scene_grid\"/>\n"
      << "  </worldbody>\n"
      << "  <include file=\"" << Esc(include) << "\"/>\n"
      << "</mujoco>\n";
    return x.str();
  }

  struct JointInfo {
    std::string name;
    bool limited;
    double lower, upper, effort, velocity;
    bool slide;
    urdf::JointMimicSharedPtr mimic;
  };

  const ImportOptions& opt_;
  ImportResult result_;
  urdf::ModelInterfaceSharedPtr model_;
  std::map<std::string, int> joint_order_;
  fs::path urdf_dir_, out_dir_, mesh_rel_dir_;
  std::string urdf_name_;
  std::map<std::string, std::string> materials_;
  std::map<std::string, MeshAsset> meshes_;
  std::vector<std::pair<std::string, std::string>> mesh_assets_;  // name, file in the meshes folder
  std::vector<JointInfo> joints_;
  std::vector<std::string> equalities_;
  UrdfExtension ext_;                             // the URDF's <teletwin> block
  std::map<std::string, double> home_;            // home position per moving joint (rad or m)
  std::map<std::string, std::string> body_of_joint_;  // MJCF body moved by each joint
  std::vector<std::string> root_children_;        // bodies attached to `base`
  std::map<std::string, double> kp_;             // servo stiffness per arm joint
  std::map<std::string, double> servo_damping_;  // servo damping added to the joint's damping
};

}  // namespace

ImportResult ImportUrdf(const ImportOptions& options) { return Importer(options).Run(); }

}  // namespace teletwin::importer
