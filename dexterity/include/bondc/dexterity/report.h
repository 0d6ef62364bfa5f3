#pragma once
/// @file
/// The outputs of `bondc analyze`: a text report with units, the same as
/// JSON, and CSV rows for trajectories (read by scripts/plot_dexterity.py).

#include <optional>
#include <ostream>
#include <string>

#include <Eigen/Core>

#include "bondc/dexterity/configuration_analysis.h"
#include "bondc/dexterity/joint_coordinates.h"
#include "bondc/dexterity/task_hierarchy.h"
#include "bondc/robot/robot_model.h"

namespace bondc::dexterity {

/// What an analysis was run on, for the reports' headings and units.
struct ReportContext {
  /// The robot.
  const robot::RobotModel& model;
  /// The analysed frame.
  const robot::Frame& frame;
  /// The joint coordinates in use.
  const JointCoordinates& coordinates;
  /// Where the joint coordinates came from ("" for the URDF's).
  std::string coordinates_source;
  /// The task hierarchy, if any.
  const TaskHierarchy* hierarchy = nullptr;
  /// The direction of the reflected mass, if any (world axes).
  std::optional<Eigen::Vector3d> direction;
};

/// The text report of one configuration: every quantity with its units and
/// the equation it implements; warnings for mixed units and singularities.
void write_text_report(std::ostream& out, const ReportContext& context,
                       const ConfigurationAnalysis& analysis);

/// The same as one JSON object (matrices as arrays of rows, vectors as
/// arrays; eigenvectors as columns, i.e. "eigenvectors"[k] is the k-th one).
void write_json_report(std::ostream& out, const ReportContext& context,
                       const ConfigurationAnalysis& analysis);

/// The header line of frame.csv: time, q, p, pose, rank, the eigenvalues and
/// eigenvectors of Lambda_eps^-1 and Lambda_p^-1, and m_u if a direction is
/// given.
void write_frame_csv_header(std::ostream& out, const ReportContext& context);

/// One row of frame.csv.
void write_frame_csv_row(std::ostream& out, const ReportContext& context, double time,
                         const ConfigurationAnalysis& analysis);

/// The header line of tasks.csv, one row per task, kind (ctm or cti) and
/// principal direction: time, task, priority, kind, k, value, unbounded,
/// conflict, u, and the thresholds a m^rob and b I_min.
void write_tasks_csv_header(std::ostream& out);

/// The rows of tasks.csv for one configuration.
void write_tasks_csv_rows(std::ostream& out, const ReportContext& context, double time,
                          const ConfigurationAnalysis& analysis);

}  // namespace bondc::dexterity
