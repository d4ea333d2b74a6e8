#include "hierarch/model/urdf_model_builder.hpp"

#include <console_bridge/console.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <urdf_parser/urdf_parser.h>

namespace hierarch {
namespace {

/// Collects what urdfdom reports while it parses, so that its diagnosis ends
/// up in our exception instead of on stderr.
class CapturedUrdfMessages : public console_bridge::OutputHandler {
 public:
  CapturedUrdfMessages() { console_bridge::useOutputHandler(this); }
  ~CapturedUrdfMessages() override { console_bridge::restorePreviousOutputHandler(); }
  CapturedUrdfMessages(const CapturedUrdfMessages&) = delete;
  CapturedUrdfMessages& operator=(const CapturedUrdfMessages&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!text_.empty()) text_ += "; ";
      text_ += text;
    }
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

Transform toTransform(const urdf::Pose& pose) {
  const Eigen::Quaterniond quat(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                pose.rotation.z);
  return Transform(quat.normalized().toRotationMatrix(),
                   Vector3(pose.position.x, pose.position.y, pose.position.z));
}

std::string formatVector(const Vector3& x) {
  std::ostringstream s;
  s << "(" << x.x() << ", " << x.y() << ", " << x.z() << ")";
  return s.str();
}

class TreeBuilder {
 public:
  TreeBuilder(const urdf::ModelInterface& urdf, std::string source, Model& model,
              std::vector<std::string> kept_fixed_joints)
      : urdf_(urdf), source_(std::move(source)), model_(model),
        kept_fixed_(std::move(kept_fixed_joints)) {}

  /// Every kept fixed joint must exist and be fixed.
  void checkKeptFixedJoints() const {
    for (std::size_t k = 0; k < kept_fixed_.size(); ++k) {
      const std::string& name = kept_fixed_[k];
      for (std::size_t j = 0; j < k; ++j)
        if (kept_fixed_[j] == name) fail("sensor joint '" + name + "' is listed twice");
      const urdf::JointConstSharedPtr joint = urdf_.getJoint(name);
      if (!joint) fail("sensor joint '" + name + "': no joint of that name");
      if (joint->type != urdf::Joint::FIXED)
        fail("sensor joint '" + name + "' is not a fixed joint");
    }
  }

  void addBody(const urdf::LinkConstSharedPtr& link, int parent, JointType type,
               const std::string& joint_name, const Transform& placement, const Vector3& axis,
               const urdf::JointLimits* limits, bool continuous) {
    Body body;
    body.name = link->name;
    body.joint_name = joint_name;
    body.parent = parent;
    body.joint = type;
    body.placement = placement;
    body.axis = axis;
    body.idx_q = model_.nq;
    body.idx_v = model_.nv;
    const bool no_dof = type == JointType::Root || type == JointType::Fixed;
    body.nq = type == JointType::FreeFlyer ? 7 : (no_dof ? 0 : 1);
    body.nv = type == JointType::FreeFlyer ? 6 : (no_dof ? 0 : 1);
    model_.nq += body.nq;
    model_.nv += body.nv;
    const int index = model_.numBodies();
    if (parent >= 0) model_.bodies[parent].children.push_back(index);
    model_.bodies.push_back(body);
    recordLimits(body, limits, continuous);
    visitLink(link, index, Transform::Identity(), FrameKind::Body);
  }

 private:
  void recordLimits(const Body& body, const urdf::JointLimits* limits, bool continuous) {
    const double inf = std::numeric_limits<double>::infinity();
    if (body.joint == JointType::FreeFlyer) {
      for (int k = 0; k < 7; ++k) lower_.push_back(-inf), upper_.push_back(inf);
      for (int k = 0; k < 6; ++k) velocity_.push_back(inf), effort_.push_back(inf);
      for (const char* n : {"base_vx", "base_vy", "base_vz", "base_wx", "base_wy", "base_wz"})
        model_.velocity_names.emplace_back(n);
      return;
    }
    if (body.nv == 0) return;
    double lo = -inf, hi = inf, vel = inf, eff = inf;
    if (limits != nullptr) {
      if (!continuous && limits->lower != limits->upper) {
        if (limits->lower > limits->upper)
          fail("joint '" + body.joint_name + "': lower limit " + std::to_string(limits->lower) +
               " is above upper limit " + std::to_string(limits->upper));
        lo = limits->lower;
        hi = limits->upper;
      }
      if (limits->velocity > 0.0) vel = limits->velocity;
      if (limits->effort > 0.0) eff = limits->effort;
    }
    lower_.push_back(lo);
    upper_.push_back(hi);
    velocity_.push_back(vel);
    effort_.push_back(eff);
    model_.velocity_names.push_back(body.joint_name);
  }

  SpatialInertia linkInertia(const urdf::Link& link) const {
    if (!link.inertial) return SpatialInertia::Zero();
    const urdf::Inertial& in = *link.inertial;
    const std::string where = "link '" + link.name + "': ";
    if (!std::isfinite(in.mass) || in.mass < 0.0)
      fail(where + "mass " + std::to_string(in.mass) + " is not a non-negative number");
    Matrix3 tensor;
    tensor << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (!tensor.allFinite()) fail(where + "inertia tensor has a non-finite entry");
    const Eigen::SelfAdjointEigenSolver<Matrix3> eig(tensor);
    const Vector3 moments = eig.eigenvalues();
    const double tol = 1e-9 * std::max(1e-12, moments.cwiseAbs().maxCoeff());
    if (moments.minCoeff() < -tol)
      fail(where + "inertia tensor is not positive semi-definite (principal moments " +
           formatVector(moments) + ")");
    if (moments(0) + moments(1) < moments(2) - tol)
      fail(where + "principal moments " + formatVector(moments) +
           " violate the triangle inequality I1 + I2 >= I3");
    if (in.mass == 0.0 && moments.maxCoeff() > tol)
      fail(where + "zero mass with a non-zero inertia tensor");
    const Transform origin = toTransform(in.origin);
    return SpatialInertia(in.mass, origin.translation,
                          origin.rotation * tensor * origin.rotation.transpose());
  }

  void visitLink(const urdf::LinkConstSharedPtr& link, int body, const Transform& body_M_link,
                 FrameKind kind) {
    // A URDF is a tree: a link reached twice closes a loop, which would
    // otherwise recurse without end.
    if (!visited_links_.insert(link->name).second)
      fail("link '" + link->name + "' is reached twice: the URDF has a kinematic loop (a URDF must be a tree)");
    if (++depth_ > kMaxTreeDepth)
      fail("link '" + link->name + "' is more than " + std::to_string(kMaxTreeDepth) +
           " joints deep from the root (the largest depth supported)");
    Frame frame;
    frame.name = link->name;
    frame.body = body;
    frame.placement = body_M_link;
    frame.kind = kind;
    frame.link_inertia = linkInertia(*link);
    model_.bodies[body].inertia += frame.link_inertia.expressedIn(body_M_link);
    model_.frames.push_back(frame);

    for (const urdf::JointSharedPtr& joint : link->child_joints) {
      if (joint->child_link_name == link->name)
        fail("joint '" + joint->name + "': link '" + link->name + "' is its own parent");
      const urdf::LinkConstSharedPtr child = urdf_.getLink(joint->child_link_name);
      if (!child) fail("joint '" + joint->name + "': child link '" + joint->child_link_name + "' not found");
      if (visited_links_.count(child->name) != 0)
        fail("joint '" + joint->name + "': link '" + child->name +
             "' is already in the tree: the URDF has a kinematic loop (a URDF must be a tree)");
      const Transform placement = body_M_link * toTransform(joint->parent_to_joint_origin_transform);
      switch (joint->type) {
        case urdf::Joint::FIXED:
          if (isKeptFixed(joint->name))
            addBody(child, body, JointType::Fixed, joint->name, placement, Vector3::UnitZ(),
                    nullptr, false);
          else
            visitLink(child, body, placement, FrameKind::FixedLink);
          break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::PRISMATIC: {
          Vector3 axis(joint->axis.x, joint->axis.y, joint->axis.z);
          if (!axis.allFinite() || axis.norm() < 1e-12)
            fail("joint '" + joint->name + "': axis " + formatVector(axis) + " is not a direction");
          axis.normalize();
          const JointType type =
              joint->type == urdf::Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
          addBody(child, body, type, joint->name, placement, axis, joint->limits.get(),
                  joint->type == urdf::Joint::CONTINUOUS);
          break;
        }
        case urdf::Joint::FLOATING:
        case urdf::Joint::PLANAR:
          fail("joint '" + joint->name + "': type '" +
               std::string(joint->type == urdf::Joint::FLOATING ? "floating" : "planar") +
               "' is not supported inside the tree (use revolute, continuous, prismatic or fixed; "
               "the floating base is chosen with the base option)");
        default:
          fail("joint '" + joint->name + "': unknown joint type");
      }
    }
    --depth_;
  }

 bool isKeptFixed(const std::string& joint_name) const {
    for (const std::string& k : kept_fixed_)
      if (k == joint_name) return true;
    return false;
  }

 public:
  [[noreturn]] void fail(const std::string& what) const { throw ModelError(source_ + ": " + what); }

  void finish() {
    auto toVector = [](const std::vector<double>& x) {
      return Eigen::Map<const VectorX>(x.data(), static_cast<Eigen::Index>(x.size())).eval();
    };
    model_.lower_position = toVector(lower_);
    model_.upper_position = toVector(upper_);
    model_.velocity_limit = toVector(velocity_);
    model_.effort_limit = toVector(effort_);
  }

 private:
  const urdf::ModelInterface& urdf_;
  std::string source_;
  Model& model_;
  std::vector<std::string> kept_fixed_;
  std::vector<double> lower_, upper_, velocity_, effort_;
  std::set<std::string> visited_links_;
  int depth_ = 0;
};

/// The <mimic> joints of the file, refused unless the options make them
/// independent joints: "joint 'a' mimics 'b' (multiplier 2, offset 0)".
void checkMimicJoints(const urdf::ModelInterface& urdf, const std::string& source,
                      UrdfModelOptions::MimicJoints policy) {
  if (policy == UrdfModelOptions::MimicJoints::Independent) return;
  std::string list;
  int count = 0;
  for (const auto& [name, joint] : urdf.joints_) {
    if (!joint || !joint->mimic) continue;
    std::ostringstream s;
    s << "'" << name << "' mimics '" << joint->mimic->joint_name << "' (multiplier " << joint->mimic->multiplier
      << ", offset " << joint->mimic->offset << ")";
    list += (list.empty() ? "" : ", ") + s.str();
    ++count;
  }
  if (count == 0) return;
  throw ModelError(source + ": " + std::to_string(count) + " mimic joint" + (count > 1 ? "s" : "") + " (" + list +
                   "): coupled joints are not supported, and as independent joints they would get their own "
                   "velocity and torque; remove the <mimic> elements, or load the model with mimic joints as "
                   "independent actuated joints (UrdfModelOptions::MimicJoints::Independent; in a controller "
                   "configuration `robot: {mimic_joints: independent}`)");
}

}  // namespace

Model buildModelFromUrdfString(const std::string& xml, const UrdfModelOptions& options,
                               const std::string& source_name) {
  urdf::ModelInterfaceSharedPtr urdf;
  std::string diagnosis;
  {
    CapturedUrdfMessages messages;
    urdf = urdf::parseURDF(xml);
    diagnosis = messages.text();
  }
  if (!urdf) {
    throw ModelError(source_name + ": not a valid URDF" +
                     (diagnosis.empty() ? std::string() : " (urdfdom: " + diagnosis + ")"));
  }
  // urdfdom links own their children through shared pointers: a kinematic
  // loop in the file is a reference cycle that would leak the whole model.
  struct ChildLinksReleaser {
    urdf::ModelInterface& model;
    ~ChildLinksReleaser() {
      for (auto& entry : model.links_) entry.second->child_links.clear();
    }
  } releaser{*urdf};
  const urdf::LinkConstSharedPtr root = urdf->getRoot();
  if (!root) throw ModelError(source_name + ": URDF has no root link");
  checkMimicJoints(*urdf, source_name, options.mimic_joints);

  Model model;
  model.name = urdf->getName();
  model.source = source_name;
  const bool floating = options.base == UrdfModelOptions::Base::Floating ||
                        (options.base == UrdfModelOptions::Base::Auto && root->name != "world");
  model.base = floating ? BaseType::Floating : BaseType::Fixed;

  TreeBuilder builder(*urdf, source_name, model, options.sensor_joints);
  builder.checkKeptFixedJoints();
  if (floating && root->name == "world")
    builder.fail("root link 'world' cannot be a floating base (remove it or use a fixed base)");
  builder.addBody(root, -1, floating ? JointType::FreeFlyer : JointType::Root,
                  floating ? "root_joint" : "", Transform::Identity(), Vector3::UnitZ(), nullptr,
                  false);
  builder.finish();
  return model;
}

Model buildModelFromUrdfFile(const std::string& path, const UrdfModelOptions& options) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ModelError(path + ": is a directory, not a URDF file");
  std::ifstream file(path);
  if (!file) throw ModelError(path + ": cannot open the file");
  std::stringstream content;
  content << file.rdbuf();
  return buildModelFromUrdfString(content.str(), options, path);
}

}  // namespace hierarch
