#include "bondc/dexterity/report.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "bondc/dexterity/mass_matrix.h"
#include "emit/json.h"

namespace bondc::dexterity {

namespace {

const std::vector<std::string> kTwistRows = {"v_x", "v_y", "v_z", "w_x", "w_y", "w_z"};
const std::vector<std::string> kWrenchColumns = {"f_x", "f_y", "f_z", "m_x", "m_y", "m_z"};
const std::vector<std::string> kAxes = {"x", "y", "z"};

// Entries smaller than this fraction of a matrix's largest are rounding noise
// and are shown as 0, so that reports do not depend on the compiler.
constexpr double kShownAsZero = 1e-12;

std::string number(double v, double scale = 0.0) {
  if (std::abs(v) <= kShownAsZero * scale) v = 0.0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v == 0.0 ? 0.0 : v);
  return buf;
}

// Full precision for files that programs read.
std::string csv_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string padded(const std::string& s, std::size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

std::string vector_text(const Eigen::VectorXd& v, const char* separator = ", ") {
  const double scale = v.cwiseAbs().maxCoeff();
  std::string s = "(";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    s += (i ? separator : "") + number(v[i], scale);
  }
  return s + ")";
}

void matrix_text(std::ostream& out, const Eigen::MatrixXd& A, const std::vector<std::string>& rows,
                 const std::vector<std::string>& columns) {
  constexpr std::size_t kWidth = 13;
  const double scale = A.cwiseAbs().maxCoeff();
  std::size_t label = 6;
  for (const std::string& r : rows) label = std::max(label, r.size() + 2);
  const auto line = [&out](std::string text) {
    text.erase(text.find_last_not_of(' ') + 1);
    out << text << "\n";
  };
  std::string heading = "  " + padded("", label);
  for (const std::string& c : columns) heading += padded(c, kWidth);
  line(heading);
  for (Eigen::Index r = 0; r < A.rows(); ++r) {
    std::string text = "  " + padded(rows[static_cast<std::size_t>(r)], label);
    for (Eigen::Index c = 0; c < A.cols(); ++c) text += padded(number(A(r, c), scale), kWidth);
    line(text);
  }
}

std::vector<std::string> joint_columns(const ReportContext& context) {
  std::vector<std::string> out;
  const auto& charts = context.coordinates.charts();
  for (std::size_t j = 0; j < charts.size(); ++j) {
    out.push_back(context.model.joints()[j].name + "[" + charts[j].unit + "]");
  }
  return out;
}

std::string units_of(const JointCoordinates& coords) {
  std::string s;
  for (const JointChart& c : coords.charts()) {
    if (s.find(c.unit) == std::string::npos) s += (s.empty() ? "" : ", ") + c.unit;
  }
  return s;
}

const char* parts_name(TaskParts p) {
  switch (p) {
    case TaskParts::kTranslation: return "translation";
    case TaskParts::kRotation: return "rotation";
    case TaskParts::kBoth: break;
  }
  return "both";
}

void ellipsoid_text(std::ostream& out, const SymmetricEigen3& e, const char* mobility_unit,
                    const char* inverse_name, const char* inverse_unit) {
  const double scale = e.values.cwiseAbs().maxCoeff();
  out << "  " << padded("axis", 6) << padded(std::string("eigenvalue [") + mobility_unit + "]", 24)
      << padded(std::string(inverse_name) + " = 1/eigenvalue [" + inverse_unit + "]", 32)
      << "direction (world)\n";
  for (int k = 2; k >= 0; --k) {
    const double lambda = e.values[k];
    const bool degenerate = !(lambda > kRankTolerance * scale);
    out << "  " << padded(std::to_string(3 - k), 6) << padded(number(lambda, scale), 24)
        << padded(degenerate ? "unbounded (degenerate)" : number(1.0 / lambda), 32)
        << vector_text(e.vectors.col(k)) << "\n";
  }
}

void principal_text(std::ostream& out, const char* label, const std::array<PrincipalValue, 3>& values,
                    const char* unit, const std::string& threshold) {
  out << "    " << label << " [" << unit << "], conflict when " << threshold << ":\n";
  for (std::size_t k = 0; k < values.size(); ++k) {
    const PrincipalValue& v = values[k];
    out << "      u" << k + 1 << " = " << padded(vector_text(v.direction), 30)
        << padded(v.unbounded ? "unbounded" : number(v.value), 14)
        << (v.conflict ? "conflict" : "ok") << "\n";
  }
}

void tasks_text(std::ostream& out, const ReportContext& context, const ConfigurationAnalysis& a) {
  const TaskHierarchy& h = *context.hierarchy;
  const double m_rob = robot_mass(context.model);
  out << "\ntask hierarchy (eqs. 3.43-3.45): a = " << number(h.a) << ", m_rob = " << number(m_rob)
      << " kg, b = " << number(h.b) << "\n";
  for (std::size_t i = 0; i < h.tasks.size(); ++i) {
    const Task& t = h.tasks[i];
    const TaskResult& r = a.tasks[i];
    out << "  priority " << t.priority << ": task '" << t.name << "', frame '"
        << context.model.frames()[static_cast<std::size_t>(t.frame)].name << "', " << parts_name(t.parts)
        << "; consistent rank " << r.rank.rank << " of " << r.rank.full_rank
        << (r.rank.singular() ? " (conflict or singularity)" : "") << "\n";
    if (t.parts != TaskParts::kRotation) {
      principal_text(out, "constrained task masses m_j (eq. 3.21)", r.masses, "kg",
                     "m_j > a m_rob = " + number(h.a * m_rob) + " kg (eq. 3.22)");
    }
    if (t.parts != TaskParts::kTranslation) {
      principal_text(out, "constrained task inertias I_r (eq. 3.28)", r.inertias, "kg m^2",
                     "I_r > b I_min = " + number(h.b * r.I_min) + " kg m^2 (eq. 3.29)");
    }
  }
}

}  // namespace

void write_text_report(std::ostream& out, const ReportContext& context, const ConfigurationAnalysis& a) {
  const robot::RobotModel& model = context.model;
  out << "robot '" << model.name() << "' (" << model.source() << "): " << model.dof() << " joints, "
      << number(robot_mass(model)) << " kg moving mass\n";
  out << "frame '" << context.frame.name << "'"
      << (context.frame.body >= 0
              ? " on body '" + model.joints()[static_cast<std::size_t>(context.frame.body)].link + "'"
              : " on the base")
      << "\n";
  out << "joint coordinates: "
      << (context.coordinates_source.empty() ? "the URDF's" : "from " + context.coordinates_source) << "\n";
  out << "  " << padded("joint", 16) << padded("URDF value", 18) << padded("coordinate", 28) << "value\n";
  for (std::size_t j = 0; j < context.coordinates.charts().size(); ++j) {
    const robot::Joint& joint = model.joints()[j];
    const JointChart& chart = context.coordinates.charts()[j];
    const auto i = static_cast<Eigen::Index>(j);
    out << "  " << padded(joint.name, 16)
        << padded(number(a.q[i]) + (joint.type == robot::JointType::kRevolute ? " rad" : " m"), 18)
        << padded(chart.text + " [" + chart.unit + "]", 28) << number(a.coordinates.p[i]) << " " << chart.unit
        << "\n";
  }

  out << "\npose world_H_" << context.frame.name << ": p = " << vector_text(a.world_H_frame.p) << " m\n";
  matrix_text(out, a.world_H_frame.R, {"R", "", ""}, kAxes);

  const std::vector<std::string> columns = joint_columns(context);
  out << "\nhybrid Jacobian J_H (eq. 2.6): v [m/s] and w [rad/s] in world axes, per unit rate of\n"
         "each column's coordinate\n";
  matrix_text(out, a.J_hybrid, kTwistRows, columns);
  out << "\nbody Jacobian J_b (eq. 3.2): v [m/s] and w [rad/s] in the frame's axes\n";
  matrix_text(out, a.J_body, kTwistRows, columns);

  out << "\nJ_H J_H^T (eq. 2.12), in the coordinates' units squared\n";
  matrix_text(out, a.JJt, kTwistRows, kTwistRows);
  if (context.coordinates.mixed_units()) {
    out << "warning: the joint coordinates mix units (" << units_of(context.coordinates)
        << "): J J^T adds terms of different units, so its eigenvalues have no meaning (appendix A.2);"
           " use Lambda^-1\n";
  } else {
    const Eigen::SelfAdjointEigenSolver<spatial::Matrix6> eig(a.JJt);
    out << "  eigenvalues: " << vector_text(eig.eigenvalues().reverse()) << " (depend on the joint coordinates)\n";
  }

  out << "\nM(q) (eq. 2.14): entry (i, j) in J s^2 / (unit_i unit_j) of the coordinates (kg m^2 for two angles)\n";
  matrix_text(out, a.M, columns, columns);

  const Mobility& m = a.mobility;
  out << "\nmobility tensor Lambda^-1 = J M^-1 J^T (eq. 2.18): twist (v, w) per momentum (f, m);\n"
         "blocks in 1/kg (v-f), 1/(kg m) (v-m, w-f) and 1/(kg m^2) (w-m); independent of the joint coordinates\n";
  matrix_text(out, m.Lambda_inv, kTwistRows, kWrenchColumns);
  out << "  rank " << m.rank.rank << " of " << m.rank.full_rank << " (min of 6 task dimensions and "
      << model.dof() << " joints)\n";
  if (m.rank.singular()) {
    out << "warning: singular configuration: the frame has lost " << m.rank.full_rank - m.rank.rank
        << " direction" << (m.rank.full_rank - m.rank.rank > 1 ? "s" : "") << " of motion it has elsewhere\n";
  }
  if (!m.rank.degenerate_directions.empty()) {
    out << "  wrenches (f [N], m [N m]) that produce no motion, held by the structure alone:\n";
    for (const Eigen::VectorXd& F : m.rank.degenerate_directions) out << "    " << vector_text(F) << "\n";
  }

  out << "\nLambda_eps^-1 (eq. 2.22), 1/(kg m^2): angular velocity per angular momentum; the same for every\n"
         "frame on this body\n";
  matrix_text(out, m.Lambda_eps_inv, {"w_x", "w_y", "w_z"}, {"m_x", "m_y", "m_z"});
  out << "  rotational dynamic dexterity ellipsoid (fig. 2.6), semi-axes along the eigenvectors:\n";
  ellipsoid_text(out, m.rotational, "1/(kg m^2)", "inertia", "kg m^2");

  out << "\nLambda_p^-1 (eqs. 2.24-2.25), 1/kg: velocity of the frame origin per linear momentum\n";
  matrix_text(out, m.Lambda_p_inv, {"v_x", "v_y", "v_z"}, {"f_x", "f_y", "f_z"});
  ellipsoid_text(out, m.translational, "1/kg", "mass", "kg");

  if (a.m_u && context.direction) {
    out << "\nreflected mass along u = " << vector_text(context.direction->normalized()) << " (eq. 2.27): m_u = "
        << (a.m_u->unbounded ? std::string("unbounded: the frame cannot move along u here")
                             : number(a.m_u->value) + " kg")
        << "\n";
  }
  if (context.hierarchy != nullptr) tasks_text(out, context, a);
}

namespace {

void json_matrix(JsonWriter& w, const Eigen::MatrixXd& A) {
  w.begin_array();
  for (Eigen::Index r = 0; r < A.rows(); ++r) {
    w.begin_array();
    for (Eigen::Index c = 0; c < A.cols(); ++c) w.value(A(r, c));
    w.end_array();
  }
  w.end_array();
}

void json_vector(JsonWriter& w, const Eigen::VectorXd& v) {
  w.begin_array();
  for (Eigen::Index i = 0; i < v.size(); ++i) w.value(v[i]);
  w.end_array();
}

void json_eigen(JsonWriter& w, const char* name, const Eigen::Matrix3d& A, const SymmetricEigen3& e) {
  w.key(name).begin_object();
  w.key("matrix");
  json_matrix(w, A);
  w.key("eigenvalues");
  json_vector(w, e.values);
  w.key("eigenvectors");
  json_matrix(w, e.vectors.transpose());
  w.end_object();
}

void json_principal(JsonWriter& w, const char* name, const std::array<PrincipalValue, 3>& values) {
  w.key(name).begin_array();
  for (const PrincipalValue& v : values) {
    w.begin_object();
    w.key("direction");
    json_vector(w, v.direction);
    w.key("unbounded").value(v.unbounded);
    if (!v.unbounded) w.key("value").value(v.value);
    w.key("conflict").value(v.conflict);
    w.end_object();
  }
  w.end_array();
}

}  // namespace

void write_json_report(std::ostream& out, const ReportContext& context, const ConfigurationAnalysis& a) {
  JsonWriter w(out);
  w.begin_object();
  w.key("robot").value(context.model.name());
  w.key("urdf").value(context.model.source());
  w.key("frame").value(context.frame.name);
  w.key("robot_mass_kg").value(robot_mass(context.model));
  w.key("q");
  json_vector(w, a.q);
  w.key("coordinates").begin_array();
  for (std::size_t j = 0; j < context.coordinates.charts().size(); ++j) {
    const JointChart& chart = context.coordinates.charts()[j];
    w.begin_object();
    w.key("joint").value(context.model.joints()[j].name);
    w.key("expression").value(chart.text);
    w.key("unit").value(chart.unit);
    w.key("value").value(a.coordinates.p[static_cast<Eigen::Index>(j)]);
    w.end_object();
  }
  w.end_array();
  w.key("coordinate_units_mixed").value(context.coordinates.mixed_units());
  w.key("pose").begin_object();
  w.key("R");
  json_matrix(w, a.world_H_frame.R);
  w.key("p");
  json_vector(w, a.world_H_frame.p);
  w.end_object();
  w.key("hybrid_jacobian");
  json_matrix(w, a.J_hybrid);
  w.key("body_jacobian");
  json_matrix(w, a.J_body);
  w.key("JJt");
  json_matrix(w, a.JJt);
  w.key("mass_matrix");
  json_matrix(w, a.M);
  w.key("Lambda_inv");
  json_matrix(w, a.mobility.Lambda_inv);
  w.key("rank").begin_object();
  w.key("rank").value(a.mobility.rank.rank);
  w.key("full_rank").value(a.mobility.rank.full_rank);
  w.key("singular").value(a.mobility.rank.singular());
  w.key("degenerate_wrenches").begin_array();
  for (const Eigen::VectorXd& F : a.mobility.rank.degenerate_directions) json_vector(w, F);
  w.end_array();
  w.end_object();
  json_eigen(w, "Lambda_eps_inv", a.mobility.Lambda_eps_inv, a.mobility.rotational);
  json_eigen(w, "Lambda_p_inv", a.mobility.Lambda_p_inv, a.mobility.translational);
  if (a.m_u && context.direction) {
    w.key("reflected_mass").begin_object();
    w.key("direction");
    json_vector(w, context.direction->normalized());
    w.key("unbounded").value(a.m_u->unbounded);
    if (!a.m_u->unbounded) w.key("kg").value(a.m_u->value);
    w.end_object();
  }
  if (context.hierarchy != nullptr) {
    w.key("tasks").begin_array();
    for (std::size_t i = 0; i < a.tasks.size(); ++i) {
      const Task& t = context.hierarchy->tasks[i];
      const TaskResult& r = a.tasks[i];
      w.begin_object();
      w.key("name").value(t.name);
      w.key("frame").value(context.model.frames()[static_cast<std::size_t>(t.frame)].name);
      w.key("priority").value(t.priority);
      w.key("parts").value(parts_name(t.parts));
      w.key("rank").value(r.rank.rank);
      w.key("full_rank").value(r.rank.full_rank);
      w.key("Lambda_c_inv");
      json_matrix(w, r.Lambda_c_inv);
      json_principal(w, "constrained_masses", r.masses);
      json_principal(w, "constrained_inertias", r.inertias);
      w.key("I_min").value(r.I_min);
      w.end_object();
    }
    w.end_array();
  }
  w.end_object();
  w.finish();
}

void write_frame_csv_header(std::ostream& out, const ReportContext& context) {
  out << "time";
  for (const robot::Joint& j : context.model.joints()) out << ",q_" << j.name;
  for (const robot::Joint& j : context.model.joints()) out << ",p_" << j.name;
  for (const std::string& a : kAxes) out << ",p" << a;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out << ",R" << r << c;
  out << ",rank,full_rank";
  for (const char* block : {"eps", "p"}) {
    for (int k = 0; k < 3; ++k) out << "," << block << "_lambda" << k + 1;
    for (int k = 0; k < 3; ++k)
      for (const std::string& a : kAxes) out << "," << block << "_u" << k + 1 << a;
  }
  if (context.direction) out << ",m_u";
  out << "\n";
}

void write_frame_csv_row(std::ostream& out, const ReportContext& context, double time,
                         const ConfigurationAnalysis& a) {
  out << csv_number(time);
  for (Eigen::Index i = 0; i < a.q.size(); ++i) out << "," << csv_number(a.q[i]);
  for (Eigen::Index i = 0; i < a.q.size(); ++i) out << "," << csv_number(a.coordinates.p[i]);
  for (int i = 0; i < 3; ++i) out << "," << csv_number(a.world_H_frame.p[i]);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out << "," << csv_number(a.world_H_frame.R(r, c));
  out << "," << a.mobility.rank.rank << "," << a.mobility.rank.full_rank;
  for (const SymmetricEigen3* e : {&a.mobility.rotational, &a.mobility.translational}) {
    for (int k = 0; k < 3; ++k) out << "," << csv_number(e->values[k]);
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) out << "," << csv_number(e->vectors(i, k));
  }
  if (context.direction) {
    out << "," << (a.m_u && !a.m_u->unbounded ? csv_number(a.m_u->value) : std::string("inf"));
  }
  out << "\n";
}

void write_tasks_csv_header(std::ostream& out) {
  out << "time,task,priority,kind,k,value,unbounded,conflict,ux,uy,uz,threshold\n";
}

void write_tasks_csv_rows(std::ostream& out, const ReportContext& context, double time,
                          const ConfigurationAnalysis& a) {
  const TaskHierarchy& h = *context.hierarchy;
  const double m_rob = robot_mass(context.model);
  for (std::size_t i = 0; i < a.tasks.size(); ++i) {
    const Task& t = h.tasks[i];
    const TaskResult& r = a.tasks[i];
    const auto rows = [&](const char* kind, const std::array<PrincipalValue, 3>& values, double threshold) {
      for (std::size_t k = 0; k < values.size(); ++k) {
        const PrincipalValue& v = values[k];
        out << csv_number(time) << "," << t.name << "," << t.priority << "," << kind << "," << k + 1 << ","
            << (v.unbounded ? std::string("inf") : csv_number(v.value)) << "," << (v.unbounded ? 1 : 0) << ","
            << (v.conflict ? 1 : 0) << "," << csv_number(v.direction.x()) << "," << csv_number(v.direction.y())
            << "," << csv_number(v.direction.z()) << "," << csv_number(threshold) << "\n";
      }
    };
    if (t.parts != TaskParts::kRotation) rows("ctm", r.masses, h.a * m_rob);
    if (t.parts != TaskParts::kTranslation) rows("cti", r.inertias, h.b * r.I_min);
  }
}

}  // namespace bondc::dexterity
