// Simbody model of a URDF robot. Compiled as C++17 without NDEBUG (see
// validation/CMakeLists.txt): Debian's Simbody is built without NDEBUG and its
// inline code must agree with the library.

#include "bondc/validation/simbody_plant.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <utility>

#include <Simbody.h>
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

namespace bondc::validation {

namespace {

SimTK::Transform to_transform(const urdf::Pose& pose) {
  const SimTK::Quaternion q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  return SimTK::Transform(SimTK::Rotation(q),
                          SimTK::Vec3(pose.position.x, pose.position.y, pose.position.z));
}

// URDF inertia: about the COM, in the axes of <inertial><origin>. Simbody's
// MassProperties want the inertia about the body origin in body axes.
SimTK::MassProperties to_mass_properties(const urdf::Link& link) {
  if (!link.inertial) {
    return SimTK::MassProperties(0.0, SimTK::Vec3(0), SimTK::Inertia(0));
  }
  const urdf::Inertial& u = *link.inertial;
  const SimTK::Transform X_LI = to_transform(u.origin);
  const SimTK::Inertia I_com_I(SimTK::Vec3(u.ixx, u.iyy, u.izz), SimTK::Vec3(u.ixy, u.ixz, u.iyz));
  const SimTK::Inertia I_com_L = I_com_I.reexpress(~X_LI.R());
  const SimTK::Inertia I_o_L = I_com_L.shiftFromMassCenter(X_LI.p(), u.mass);
  return SimTK::MassProperties(u.mass, X_LI.p(), I_o_L);
}

// Applies the held joint torques as mobility forces.
class JointTorqueForce : public SimTK::Force::Custom::Implementation {
 public:
  JointTorqueForce(const std::vector<SimTK::MobilizedBody>* joints, const Eigen::VectorXd* tau)
      : joints_(joints), tau_(tau) {}
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& /*bodyForces*/,
                 SimTK::Vector_<SimTK::Vec3>& /*particleForces*/,
                 SimTK::Vector& mobilityForces) const override {
    for (std::size_t i = 0; i < joints_->size(); ++i) {
      (*joints_)[i].applyOneMobilityForce(state, SimTK::MobilizerUIndex(0),
                                          (*tau_)[static_cast<Eigen::Index>(i)], mobilityForces);
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State& /*state*/) const override { return 0.0; }

 private:
  const std::vector<SimTK::MobilizedBody>* joints_;
  const Eigen::VectorXd* tau_;
};

// Brakes: a Coulomb friction torque per joint, regularised by tanh, while the
// brakes are engaged (holding torques all zero otherwise).
class BrakeForce : public SimTK::Force::Custom::Implementation {
 public:
  BrakeForce(const std::vector<SimTK::MobilizedBody>* joints, const Eigen::VectorXd* holding,
             const double* slip_velocity)
      : joints_(joints), holding_(holding), slip_velocity_(slip_velocity) {}
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& /*bodyForces*/,
                 SimTK::Vector_<SimTK::Vec3>& /*particleForces*/,
                 SimTK::Vector& mobilityForces) const override {
    for (std::size_t i = 0; i < joints_->size(); ++i) {
      const double h = (*holding_)[static_cast<Eigen::Index>(i)];
      if (h > 0.0) {
        const double u = (*joints_)[i].getOneU(state, 0);
        (*joints_)[i].applyOneMobilityForce(state, SimTK::MobilizerUIndex(0),
                                            -h * std::tanh(u / *slip_velocity_), mobilityForces);
      }
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State& /*state*/) const override { return 0.0; }

 private:
  const std::vector<SimTK::MobilizedBody>* joints_;
  const Eigen::VectorXd* holding_;
  const double* slip_velocity_;
};

struct LinkRef {
  SimTK::MobilizedBody body;  // mobilized body the link is fixed to
  SimTK::Transform X_BL;      // link frame in that body
};

Eigen::VectorXd read_q(const SimTK::State& s, const std::vector<SimTK::MobilizedBody>& joints) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(joints.size()));
  for (std::size_t i = 0; i < joints.size(); ++i) {
    q[static_cast<Eigen::Index>(i)] = joints[i].getOneQ(s, 0);
  }
  return q;
}

Eigen::VectorXd read_u(const SimTK::State& s, const std::vector<SimTK::MobilizedBody>& joints) {
  Eigen::VectorXd u(static_cast<Eigen::Index>(joints.size()));
  for (std::size_t i = 0; i < joints.size(); ++i) {
    u[static_cast<Eigen::Index>(i)] = joints[i].getOneU(s, 0);
  }
  return u;
}

// Forwards the plant's external force elements to Simbody.
class ExternalForceAdapter : public SimTK::Force::Custom::Implementation {
 public:
  ExternalForceAdapter(std::shared_ptr<const ExternalForceElement> element,
                       const std::vector<SimTK::MobilizedBody>* joints,
                       const std::map<std::string, LinkRef>* links)
      : element_(std::move(element)), joints_(joints), links_(links) {}
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& /*particleForces*/,
                 SimTK::Vector& mobilityForces) const override {
    ExternalLoads loads;
    element_->apply(state.getTime(), read_q(state, *joints_), read_u(state, *joints_), loads);
    for (const ExternalLoads::LinkWrench& w : loads.link_wrenches) {
      const auto it = links_->find(w.link);
      if (it == links_->end()) {
        continue;
      }
      const SimTK::Vec3 f(w.world_F.f.x(), w.world_F.f.y(), w.world_F.f.z());
      const SimTK::Vec3 m(w.world_F.m.x(), w.world_F.m.y(), w.world_F.m.z());
      // A moment about the link origin plus the force at the link origin.
      it->second.body.applyForceToBodyPoint(state, it->second.X_BL.p(), f, bodyForces);
      it->second.body.applyBodyTorque(state, m, bodyForces);
    }
    for (Eigen::Index i = 0; i < loads.joint_torques.size() &&
                             i < static_cast<Eigen::Index>(joints_->size());
         ++i) {
      (*joints_)[static_cast<std::size_t>(i)].applyOneMobilityForce(
          state, SimTK::MobilizerUIndex(0), loads.joint_torques[i], mobilityForces);
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State& /*state*/) const override { return 0.0; }

 private:
  std::shared_ptr<const ExternalForceElement> element_;
  const std::vector<SimTK::MobilizedBody>* joints_;
  const std::map<std::string, LinkRef>* links_;
};

}  // namespace

struct SimbodyPlant::Impl {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::Force::UniformGravity gravity;
  std::vector<SimTK::MobilizedBody> joints;  // one per coordinate
  std::vector<SimTK::MobilizedBody> rotors;  // per coordinate; invalid when none
  double gear_ratio = 1.0;
  std::vector<std::string> names;
  std::vector<double> lower, upper, damping;
  std::map<std::string, LinkRef> links;
  Eigen::VectorXd tau;
  Eigen::VectorXd brake_holding;  // zero while the brakes are released
  double brake_slip_velocity = 0.01;
  bool brakes = false;
  double brake_lock_energy = 0.0;
  SimTK::State state;         // the simulation state
  mutable SimTK::State work;  // scratch state for reference computations
  std::unique_ptr<SimTK::RungeKuttaMersonIntegrator> integrator;

  // Depth-first over the URDF tree, as the generated code does.
  bool add_children(const urdf::ModelInterface& urdf, const urdf::Link& link, const LinkRef& ref,
                    const std::string& file, std::string& error) {
    for (const urdf::JointSharedPtr& joint : link.child_joints) {
      const urdf::LinkConstSharedPtr child = urdf.getLink(joint->child_link_name);
      const SimTK::Transform X_BJ = ref.X_BL * to_transform(joint->parent_to_joint_origin_transform);
      const SimTK::MassProperties mp = to_mass_properties(*child);
      SimTK::MobilizedBody parent = ref.body;
      if (joint->type == urdf::Joint::FIXED) {
        LinkRef child_ref{ref.body, X_BJ};
        if (mp.getMass() > 0.0) {
          const SimTK::MobilizedBody::Weld weld(parent, X_BJ, SimTK::Body::Rigid(mp),
                                                SimTK::Transform());
          child_ref = LinkRef{weld, SimTK::Transform()};
        }
        links[child->name] = child_ref;
        if (!add_children(urdf, *child, child_ref, file, error)) {
          return false;
        }
        continue;
      }
      const SimTK::UnitVec3 axis(SimTK::Vec3(joint->axis.x, joint->axis.y, joint->axis.z));
      SimTK::MobilizedBody body;
      if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS) {
        // Pin rotates about the common z axis of its F and M frames.
        const SimTK::Rotation R_JZ(axis, SimTK::ZAxis);
        body = SimTK::MobilizedBody::Pin(parent, X_BJ * SimTK::Transform(R_JZ),
                                         SimTK::Body::Rigid(mp), SimTK::Transform(R_JZ));
      } else if (joint->type == urdf::Joint::PRISMATIC) {
        // Slider translates along the common x axis.
        const SimTK::Rotation R_JX(axis, SimTK::XAxis);
        body = SimTK::MobilizedBody::Slider(parent, X_BJ * SimTK::Transform(R_JX),
                                            SimTK::Body::Rigid(mp), SimTK::Transform(R_JX));
      } else {
        error = file + ": error: joint '" + joint->name + "' has a type the plant does not support";
        return false;
      }
      joints.push_back(body);
      names.push_back(joint->name);
      const bool limited = joint->type != urdf::Joint::CONTINUOUS && joint->limits;
      lower.push_back(limited ? joint->limits->lower : -std::numeric_limits<double>::infinity());
      upper.push_back(limited ? joint->limits->upper : std::numeric_limits<double>::infinity());
      damping.push_back(joint->dynamics ? joint->dynamics->damping : 0.0);
      const LinkRef child_ref{body, SimTK::Transform()};
      links[child->name] = child_ref;
      if (!add_children(urdf, *child, child_ref, file, error)) {
        return false;
      }
    }
    return true;
  }

  void set_work(const Eigen::VectorXd& q, const Eigen::VectorXd* u) const {
    for (std::size_t i = 0; i < joints.size(); ++i) {
      joints[i].setOneQ(work, 0, q[static_cast<Eigen::Index>(i)]);
      joints[i].setOneU(work, 0, u ? (*u)[static_cast<Eigen::Index>(i)] : 0.0);
    }
  }

  SimTK::Transform frame_transform(const LinkRef& ref, const FrameSpec& frame) const {
    const SimTK::Rotation R(SimTK::Mat33(frame.link_H_frame.R(0, 0), frame.link_H_frame.R(0, 1),
                                         frame.link_H_frame.R(0, 2), frame.link_H_frame.R(1, 0),
                                         frame.link_H_frame.R(1, 1), frame.link_H_frame.R(1, 2),
                                         frame.link_H_frame.R(2, 0), frame.link_H_frame.R(2, 1),
                                         frame.link_H_frame.R(2, 2)),
                             true);
    const SimTK::Vec3 p(frame.link_H_frame.p.x(), frame.link_H_frame.p.y(),
                        frame.link_H_frame.p.z());
    return ref.X_BL * SimTK::Transform(R, p);
  }
};

std::unique_ptr<SimbodyPlant> SimbodyPlant::create(const std::string& path,
                                                   const PlantOptions& options,
                                                   std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": error: cannot open the URDF file";
    return nullptr;
  }
  std::ostringstream text;
  text << in.rdbuf();
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(text.str());
  if (!urdf) {
    error = path + ": error: malformed URDF";
    return nullptr;
  }
  auto impl = std::make_unique<Impl>();
  impl->system.setUseUniformBackground(true);
  const SimTK::Vec3 g(options.gravity.x(), options.gravity.y(), options.gravity.z());
  impl->gravity = SimTK::Force::UniformGravity(impl->forces, impl->matter, g);
  const LinkRef base{impl->matter.Ground(), SimTK::Transform()};
  impl->links[urdf->getRoot()->name] = base;
  if (!impl->add_children(*urdf, *urdf->getRoot(), base, path, error)) {
    return nullptr;
  }
  for (const PayloadSpec& payload : options.payloads) {
    const auto link = impl->links.find(payload.link);
    if (link == impl->links.end()) {
      error = path + ": error: the URDF has no link '" + payload.link + "' to carry a payload";
      return nullptr;
    }
    const SimTK::MassProperties mp(
        payload.mass, SimTK::Vec3(0),
        SimTK::Inertia(SimTK::Vec3(payload.inertia.x(), payload.inertia.y(), payload.inertia.z())));
    const SimTK::Vec3 com(payload.com.x(), payload.com.y(), payload.com.z());
    SimTK::MobilizedBody parent = link->second.body;
    SimTK::MobilizedBody::Weld(parent, link->second.X_BL * SimTK::Transform(com),
                               SimTK::Body::Rigid(mp), SimTK::Transform());
  }
  impl->tau = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(impl->joints.size()));
  if (options.joint_damping) {
    for (std::size_t i = 0; i < impl->joints.size(); ++i) {
      if (impl->damping[i] > 0.0) {
        SimTK::Force::MobilityLinearDamper(impl->forces, impl->joints[i], SimTK::MobilizerUIndex(0),
                                           impl->damping[i]);
      }
    }
  }
  impl->rotors.resize(impl->joints.size());
  impl->gear_ratio = options.gear_ratio;
  for (std::size_t i = 0; i < impl->joints.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    if (k >= options.reflected_inertia.size() || !(options.reflected_inertia[k] > 0.0)) {
      continue;
    }
    const double axial = options.reflected_inertia[k] / (options.gear_ratio * options.gear_ratio);
    // Simbody wants mass with inertia: 1 mg on the axis (its weight, 1e-5 N,
    // is far below anything the tests resolve).
    const SimTK::MassProperties rotor_mp(
        1e-6, SimTK::Vec3(0), SimTK::Inertia(SimTK::Vec3(0.5 * axial, 0.5 * axial, axial)));
    const SimTK::MobilizedBody& joint = impl->joints[i];
    // Same inboard frame as the joint's Pin: its z axis is the joint axis.
    SimTK::MobilizedBody& parent =
        impl->matter.updMobilizedBody(joint.getParentMobilizedBody().getMobilizedBodyIndex());
    impl->rotors[i] = SimTK::MobilizedBody::Pin(parent,
                                                joint.getDefaultInboardFrame(),
                                                SimTK::Body::Rigid(rotor_mp), SimTK::Transform());
    // gear_ratio * u_joint - u_rotor = 0.
    SimTK::Vector coefficients(3);
    coefficients[0] = options.gear_ratio;
    coefficients[1] = -1.0;
    coefficients[2] = 0.0;
    SimTK::Constraint::SpeedCoupler(
        impl->matter, new SimTK::Function::Linear(coefficients),
        std::vector<SimTK::MobilizedBodyIndex>{joint.getMobilizedBodyIndex(),
                                               impl->rotors[i].getMobilizedBodyIndex()},
        std::vector<SimTK::MobilizerUIndex>{SimTK::MobilizerUIndex(0), SimTK::MobilizerUIndex(0)});
  }
  SimTK::Force::Custom(impl->forces, new JointTorqueForce(&impl->joints, &impl->tau));
  impl->brake_holding = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(impl->joints.size()));
  SimTK::Force::Custom(impl->forces, new BrakeForce(&impl->joints, &impl->brake_holding,
                                                    &impl->brake_slip_velocity));
  for (const auto& element : options.external_forces) {
    SimTK::Force::Custom(impl->forces,
                         new ExternalForceAdapter(element, &impl->joints, &impl->links));
  }
  impl->state = impl->system.realizeTopology();
  impl->system.realizeModel(impl->state);
  impl->work = impl->state;
  impl->integrator = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(impl->system);
  impl->integrator->setAccuracy(options.integrator_accuracy);
  // Stop exactly at each controller sample instead of interpolating, so the
  // torque change of the zero-order hold applies to the true state.
  impl->integrator->setAllowInterpolation(false);
  return std::unique_ptr<SimbodyPlant>(new SimbodyPlant(std::move(impl)));
}

SimbodyPlant::SimbodyPlant(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {
  reset(Eigen::VectorXd::Zero(dof()), Eigen::VectorXd::Zero(dof()));
}

SimbodyPlant::~SimbodyPlant() = default;

int SimbodyPlant::dof() const noexcept { return static_cast<int>(impl_->joints.size()); }

const std::vector<std::string>& SimbodyPlant::joint_names() const noexcept { return impl_->names; }

Eigen::VectorXd SimbodyPlant::lower_limits() const {
  return Eigen::Map<const Eigen::VectorXd>(impl_->lower.data(), dof());
}

Eigen::VectorXd SimbodyPlant::upper_limits() const {
  return Eigen::Map<const Eigen::VectorXd>(impl_->upper.data(), dof());
}

Eigen::MatrixXd SimbodyPlant::mass_matrix(const Eigen::VectorXd& q) const {
  impl_->set_work(q, nullptr);
  impl_->system.realize(impl_->work, SimTK::Stage::Position);
  SimTK::Matrix M;
  impl_->matter.calcM(impl_->work, M);
  Eigen::MatrixXd out(dof(), dof());
  for (int r = 0; r < dof(); ++r) {
    for (int c = 0; c < dof(); ++c) {
      out(r, c) = M(impl_->joints[static_cast<std::size_t>(r)].getFirstUIndex(impl_->work),
                    impl_->joints[static_cast<std::size_t>(c)].getFirstUIndex(impl_->work));
    }
  }
  return out;
}

Eigen::VectorXd SimbodyPlant::inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                               const Eigen::VectorXd& qdd) const {
  impl_->set_work(q, &qd);
  impl_->system.realize(impl_->work, SimTK::Stage::Velocity);
  const int nb = impl_->matter.getNumBodies();
  SimTK::Vector_<SimTK::SpatialVec> body_forces(nb, SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  SimTK::Vector_<SimTK::Vec3> particle_forces(0);
  SimTK::Vector mobility_forces(impl_->work.getNU(), 0.0);
  // Gravity only: the generated inverse dynamics has no damping or inputs.
  impl_->gravity.calcForceContribution(impl_->work, body_forces, particle_forces, mobility_forces);
  SimTK::Vector udot(impl_->work.getNU(), 0.0);
  for (int i = 0; i < dof(); ++i) {
    udot[impl_->joints[static_cast<std::size_t>(i)].getFirstUIndex(impl_->work)] = qdd[i];
  }
  SimTK::Vector residual;
  impl_->matter.calcResidualForceIgnoringConstraints(impl_->work, mobility_forces, body_forces,
                                                     udot, residual);
  Eigen::VectorXd tau(dof());
  for (int i = 0; i < dof(); ++i) {
    tau[i] = residual[impl_->joints[static_cast<std::size_t>(i)].getFirstUIndex(impl_->work)];
  }
  return tau;
}

Eigen::VectorXd SimbodyPlant::gravity_torques(const Eigen::VectorXd& q) const {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(dof());
  return inverse_dynamics(q, zero, zero);
}

Eigen::VectorXd SimbodyPlant::coriolis_transpose(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
  const double speed = qd.lpNorm<Eigen::Infinity>();
  if (!(speed > 0.0)) return Eigen::VectorXd::Zero(dof());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(dof());
  const Eigen::VectorXd c_qd = inverse_dynamics(q, qd, zero) - gravity_torques(q);
  const double s = 1e-5 / speed;
  const Eigen::MatrixXd m_dot = (mass_matrix(q + s * qd) - mass_matrix(q - s * qd)) / (2.0 * s);
  return m_dot * qd - c_qd;
}

bool SimbodyPlant::frame_pose(const Eigen::VectorXd& q, const FrameSpec& frame,
                              spatial::SE3& out) const {
  const auto it = impl_->links.find(frame.link);
  if (it == impl_->links.end()) {
    return false;
  }
  impl_->set_work(q, nullptr);
  impl_->system.realize(impl_->work, SimTK::Stage::Position);
  const SimTK::Transform X_GF =
      it->second.body.getBodyTransform(impl_->work) * impl_->frame_transform(it->second, frame);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      out.R(r, c) = X_GF.R()[r][c];
    }
    out.p[r] = X_GF.p()[r];
  }
  return true;
}

bool SimbodyPlant::hybrid_jacobian(const Eigen::VectorXd& q, const FrameSpec& frame,
                                   Eigen::MatrixXd& J) const {
  const auto it = impl_->links.find(frame.link);
  if (it == impl_->links.end()) {
    return false;
  }
  impl_->set_work(q, nullptr);
  impl_->system.realize(impl_->work, SimTK::Stage::Position);
  const SimTK::Transform X_BF = impl_->frame_transform(it->second, frame);
  SimTK::RowVector_<SimTK::SpatialVec> JF;
  impl_->matter.calcFrameJacobian(impl_->work, it->second.body.getMobilizedBodyIndex(), X_BF.p(),
                                  JF);
  J.resize(6, dof());
  for (int i = 0; i < dof(); ++i) {
    // Simbody's spatial velocity is (w, v); bondc's twist is (v, w).
    const SimTK::SpatialVec& col =
        JF[impl_->joints[static_cast<std::size_t>(i)].getFirstUIndex(impl_->work)];
    for (int k = 0; k < 3; ++k) {
      J(k, i) = col[1][k];
      J(k + 3, i) = col[0][k];
    }
  }
  return true;
}

bool SimbodyPlant::body_jacobian(const Eigen::VectorXd& q, const FrameSpec& frame,
                                 Eigen::MatrixXd& J) const {
  spatial::SE3 world_H_frame;
  if (!frame_pose(q, frame, world_H_frame) || !hybrid_jacobian(q, frame, J)) {
    return false;
  }
  const Eigen::Matrix3d Rt = world_H_frame.R.transpose();
  J.topRows(3) = Rt * J.topRows(3);
  J.bottomRows(3) = Rt * J.bottomRows(3);
  return true;
}

double SimbodyPlant::kinetic_energy(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
  impl_->set_work(q, &qd);
  impl_->system.realize(impl_->work, SimTK::Stage::Velocity);
  return impl_->matter.calcKineticEnergy(impl_->work);
}

double SimbodyPlant::potential_energy(const Eigen::VectorXd& q) const {
  impl_->set_work(q, nullptr);
  impl_->system.realize(impl_->work, SimTK::Stage::Position);
  return impl_->gravity.calcPotentialEnergyContribution(impl_->work);
}

void SimbodyPlant::reset(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double t) {
  impl_->tau.setZero();
  impl_->brake_holding.setZero();
  impl_->brakes = false;
  impl_->brake_lock_energy = 0.0;
  for (const SimTK::MobilizedBody& joint : impl_->joints) {
    joint.unlock(impl_->state);
  }
  for (const SimTK::MobilizedBody& rotor : impl_->rotors) {
    if (rotor.isInSubsystem()) {
      rotor.unlock(impl_->state);
    }
  }
  impl_->state.setTime(t);
  for (std::size_t i = 0; i < impl_->joints.size(); ++i) {
    impl_->joints[i].setOneQ(impl_->state, 0, q[static_cast<Eigen::Index>(i)]);
    impl_->joints[i].setOneU(impl_->state, 0, qd[static_cast<Eigen::Index>(i)]);
    if (impl_->rotors[i].isInSubsystem()) {
      impl_->rotors[i].setOneQ(impl_->state, 0, 0.0);
      impl_->rotors[i].setOneU(impl_->state, 0, impl_->gear_ratio * qd[static_cast<Eigen::Index>(i)]);
    }
  }
  impl_->system.realize(impl_->state, SimTK::Stage::Acceleration);
  impl_->integrator->initialize(impl_->state);
}

void SimbodyPlant::set_joint_torques(const Eigen::VectorXd& tau) {
  impl_->tau = tau;
  // The forces changed discontinuously: the integrator must re-evaluate them.
  impl_->integrator->reinitialize(SimTK::Stage::Dynamics, false);
}

void SimbodyPlant::advance_to(double t) {
  // While a brake slips, return after every internal step to lock the joints
  // that came (nearly) to rest.
  const bool slipping = impl_->brakes && locked_joints() < dof();
  impl_->integrator->setReturnEveryInternalStep(slipping);
  while (impl_->integrator->getTime() < t) {
    const SimTK::Integrator::SuccessfulStepStatus status = impl_->integrator->stepTo(t);
    if (status == SimTK::Integrator::EndOfSimulation) {
      break;
    }
    if (slipping) {
      SimTK::State s = impl_->integrator->getState();
      bool changed = false;
      for (const SimTK::MobilizedBody& joint : impl_->joints) {
        if (!joint.isLocked(s) &&
            std::fabs(joint.getOneU(s, 0)) < 2.0 * impl_->brake_slip_velocity) {
          joint.lock(s, SimTK::Motion::Position);
          changed = true;
        }
      }
      if (changed) {
        // The lock sets the joint's u to 0; initialize() projects the rotor
        // speeds onto their couplers. What that removes is the lock's loss.
        const double before = impl_->matter.calcKineticEnergy(impl_->integrator->getState());
        impl_->system.realize(s, SimTK::Stage::Acceleration);
        impl_->integrator->initialize(s);
        const SimTK::State& after = impl_->integrator->getState();
        impl_->system.realize(after, SimTK::Stage::Velocity);
        impl_->brake_lock_energy += before - impl_->matter.calcKineticEnergy(after);
        impl_->integrator->setReturnEveryInternalStep(locked_joints() < dof());
      }
    }
  }
  impl_->state = impl_->integrator->getState();
}

void SimbodyPlant::engage_brakes(const Eigen::VectorXd& holding_torque, double slip_velocity) {
  impl_->brake_holding = holding_torque;
  impl_->brake_slip_velocity = slip_velocity;
  impl_->brakes = true;
  impl_->integrator->reinitialize(SimTK::Stage::Dynamics, false);
}

bool SimbodyPlant::brakes_engaged() const noexcept { return impl_->brakes; }

int SimbodyPlant::locked_joints() const noexcept {
  const SimTK::State& s = impl_->integrator->getState();
  int n = 0;
  for (const SimTK::MobilizedBody& joint : impl_->joints) {
    n += joint.isLocked(s) ? 1 : 0;
  }
  return n;
}

double SimbodyPlant::brake_lock_energy() const noexcept { return impl_->brake_lock_energy; }

double SimbodyPlant::time() const { return impl_->integrator->getTime(); }

Eigen::VectorXd SimbodyPlant::q() const {
  return read_q(impl_->integrator->getState(), impl_->joints);
}

Eigen::VectorXd SimbodyPlant::qd() const {
  return read_u(impl_->integrator->getState(), impl_->joints);
}

const Eigen::VectorXd& SimbodyPlant::joint_torques() const noexcept { return impl_->tau; }

double SimbodyPlant::current_kinetic_energy() const {
  const SimTK::State& s = impl_->integrator->getState();
  impl_->system.realize(s, SimTK::Stage::Velocity);
  return impl_->matter.calcKineticEnergy(s);
}

double SimbodyPlant::current_potential_energy() const {
  const SimTK::State& s = impl_->integrator->getState();
  impl_->system.realize(s, SimTK::Stage::Position);
  return impl_->gravity.calcPotentialEnergyContribution(s);
}

}  // namespace bondc::validation
