// Bindings of core/io (recorded sessions), perception's session recorder and the session module
// (perceive_session, plan_session, write_session_output, session_summary).

#include "bindings.h"

#include "baseplan/io/session.h"
#include "baseplan/perception/session_recorder.h"
#include "baseplan/session/session_perception.h"
#include "baseplan/session/session_plan.h"

namespace baseplan::python {

void bindIo(py::module_& m) {
  using namespace io;
  py::enum_<Placement>(m, "Placement", "How a tray's parts lie: regular (boxes) or random (a bin).")
      .value("REGULAR", Placement::kRegular)
      .value("RANDOM", Placement::kRandom);
  py::class_<CameraFrame>(m, "CameraFrame", "One recorded image with its camera.")
      .def(py::init<>())
      .def_readwrite("image", &CameraFrame::image, "absolute path (PNG/TIFF/.npy)")
      .def_readwrite("intrinsics", &CameraFrame::intrinsics, "camera_info YAML path")
      .def_readwrite("X_MapCamera", &CameraFrame::X_MapCamera, "4x4 camera pose in Map")
      .def_readwrite("depth_scale", &CameraFrame::depth_scale, "metres per unit of 16-bit depth");
  py::class_<TrayRecording>(m, "TrayRecording", "A tray's tag images and depth frames.")
      .def(py::init<>())
      .def_readwrite("tray_id", &TrayRecording::tray_id, "tray id")
      .def_readwrite("placement", &TrayRecording::placement, "Placement")
      .def_readwrite("tag_images", &TrayRecording::tag_images, "CameraFrame list")
      .def_readwrite("depth_frames", &TrayRecording::depth_frames, "CameraFrame list")
      .def_readwrite("pose_stated", &TrayRecording::pose_stated,
                     "the session states X_MapTray (no tag images)")
      .def_readwrite("X_MapTray", &TrayRecording::X_MapTray, "4x4 stated tray pose in Map");
  py::class_<DatabaseSettings>(m, "DatabaseSettings", "The session's reachability database.")
      .def(py::init<>())
      .def_readwrite("path", &DatabaseSettings::path, "file (the cache path by default)")
      .def_readwrite("joint_step", &DatabaseSettings::joint_step, "[rad]")
      .def_readwrite("xyz_resolution", &DatabaseSettings::xyz_resolution, "[m]")
      .def_readwrite("rpy_resolution", &DatabaseSettings::rpy_resolution, "[rad]");
  py::class_<SessionTask>(m, "SessionTask", "What to plan: scheme and update stops.")
      .def(py::init<>())
      .def_readwrite("scheme", &SessionTask::scheme, "all | updateR | updateT")
      .def_readwrite("update_stops", &SessionTask::update_stops, "fewest | static")
      .def_readwrite("objects_per_round", &SessionTask::objects_per_round, "1");
  py::class_<SessionGraspability>(m, "SessionGraspability",
                                  "Graspability settings the session states (0: not stated).")
      .def(py::init<>())
      .def_readwrite("levels", &SessionGraspability::levels, "depth levels")
      .def_readwrite("level_step", &SessionGraspability::level_step, "[m] between levels")
      .def_readwrite("pile_above_rim", &SessionGraspability::pile_above_rim,
                     "[m] grasps kept up to this above the rim (negative: not stated)");
  py::class_<Session>(m, "Session", "A recorded session (session.yaml).")
      .def_readonly("name", &Session::name, "session name")
      .def_readonly("folder", &Session::folder, "absolute folder")
      .def_readonly("source", &Session::source, "absolute path of session.yaml")
      .def_readonly("scenario", &Session::scenario, "scene.Scenario")
      .def_readonly("database", &Session::database, "DatabaseSettings")
      .def_readonly("task", &Session::task, "SessionTask")
      .def_readonly("graspability", &Session::graspability, "SessionGraspability")
      .def_readonly("recordings", &Session::recordings, "TrayRecording list");
  m.def("load_session", &loadSession, py::arg("path"),
        "Loads <folder>/session.yaml (or the YAML file itself). Raises InputError naming file "
        "and field.");
  m.def("default_database_path", &defaultDatabasePath, py::arg("settings"), py::arg("robot_name"),
        py::arg("robot_hash"),
        "The cache file for these database parameters and robot, named after the robot (see "
        "io/session.h).");
}

void bindRecorder(py::module_& m) {
  using namespace perception;
  py::class_<SessionRecorderOptions>(m, "SessionRecorderOptions",
                                     "Options of record_session (perception/session_recorder.h).")
      .def(py::init<>())
      .def_readwrite("random_trays", &SessionRecorderOptions::random_trays,
                     "tray ids recorded as random bins")
      .def_readwrite("captures", &SessionRecorderOptions::captures, "depth captures per bin")
      .def_readwrite("seed", &SessionRecorderOptions::seed, "piles and noise")
      .def_readwrite("intrinsics", &SessionRecorderOptions::intrinsics, "CameraIntrinsics")
      .def_readwrite("depth_noise", &SessionRecorderOptions::depth_noise, "[m]")
      .def_readwrite("pile", &SessionRecorderOptions::pile, "PileOptions")
      .def_readwrite("name", &SessionRecorderOptions::name, "session name; '': the folder's")
      .def_readwrite("overwrite", &SessionRecorderOptions::overwrite,
                     "replace an existing output folder")
      .def("validate", &SessionRecorderOptions::validate,
           "Empty string when valid, else what is wrong.");
  py::class_<SessionRecordResult>(m, "SessionRecordResult", "What record_session wrote.")
      .def_readonly("folder", &SessionRecordResult::folder, "absolute folder")
      .def_readonly("trays", &SessionRecordResult::trays, "trays")
      .def_readonly("tag_images", &SessionRecordResult::tag_images, "tag images")
      .def_readonly("depth_frames", &SessionRecordResult::depth_frames, "depth frames")
      .def_readonly("pile_parts", &SessionRecordResult::pile_parts, "parts over all piles")
      .def_readonly("bytes", &SessionRecordResult::bytes, "folder size");
  m.def("record_session", &recordSession, py::arg("scenario"), py::arg("out_dir"),
        py::arg("options") = SessionRecorderOptions{}, py::call_guard<py::gil_scoped_release>(),
        "Renders a synthetic session (tag images, depth frames) of a scenario loaded from a file.");
}

void bindSession(py::module_& m) {
  using namespace session;
  py::class_<SessionPerceptionOptions>(m, "SessionPerceptionOptions",
                                       "Options of perceive_session.")
      .def(py::init<>())
      .def_readwrite("tags", &SessionPerceptionOptions::tags, "perception.TagDetectorOptions")
      .def_readwrite("localizer", &SessionPerceptionOptions::localizer,
                     "perception.TrayLocalizerOptions")
      .def_readwrite("cuboids", &SessionPerceptionOptions::cuboids, "perception.CuboidFitOptions")
      .def_readwrite("graspability", &SessionPerceptionOptions::graspability,
                     "perception.GraspabilityOptions")
      .def_readwrite("grasp_union", &SessionPerceptionOptions::grasp_union,
                     "perception.GraspUnionOptions")
      .def_readwrite("box_merge_distance", &SessionPerceptionOptions::box_merge_distance, "[m]")
      .def_readwrite("pile_above_rim", &SessionPerceptionOptions::pile_above_rim,
                     "[m] random bins: grasps kept from the floor up to this above the rim")
      .def_readwrite("bin_slack", &SessionPerceptionOptions::bin_slack,
                     "[m] random bins: slack of the bin's walls and floor for that check")
      .def_readwrite("ground_truth", &SessionPerceptionOptions::ground_truth,
                     "skip perception: the scenario's poses and objects")
      .def_readwrite("overlays", &SessionPerceptionOptions::overlays, "keep overlay images")
      .def_readwrite("threads", &SessionPerceptionOptions::threads,
                     "trays perceived at once (0: all hardware threads)")
      .def("validate", &SessionPerceptionOptions::validate,
           "Empty string when valid, else what is wrong.");
  py::class_<TrayPerception>(m, "TrayPerception", "What perception found for one tray.")
      .def_readonly("tray_id", &TrayPerception::tray_id, "tray id")
      .def_readonly("placement", &TrayPerception::placement, "io.Placement")
      .def_readonly("ok", &TrayPerception::ok, "perceived")
      .def_readonly("message", &TrayPerception::message, "what was found, or why not")
      .def_readonly("X_MapTray", &TrayPerception::X_MapTray, "4x4 perceived tray pose")
      .def_readonly("correction_m", &TrayPerception::correction_m, "[m] from nominal")
      .def_readonly("correction_rad", &TrayPerception::correction_rad, "[rad] from nominal")
      .def_readonly("pose_stated", &TrayPerception::pose_stated,
                    "the pose is the session's stated one (no tag images)")
      .def_readonly("tags_detected", &TrayPerception::tags_detected, "tag detections")
      .def_readonly("tags_refined_on_image", &TrayPerception::tags_refined_on_image,
                    "of which refined on the image")
      .def_readonly("cuboids", &TrayPerception::cuboids, "regular: perception.FittedCuboid list")
      .def_readonly("grasps_per_capture", &TrayPerception::grasps_per_capture, "random")
      .def_readonly("grasps_outside_bin", &TrayPerception::grasps_outside_bin,
                    "random: per frame, grasps dropped as outside the bin")
      .def_readonly("united_grasps", &TrayPerception::united_grasps, "random")
      .def_readonly("targets", &TrayPerception::targets, "objects or grasp groups");
  py::enum_<SessionPerception::Status>(m, "SessionPerceptionStatus")
      .value("OK", SessionPerception::Status::kOk)
      .value("FAILED", SessionPerception::Status::kFailed);
  py::class_<SessionPerception>(m, "SessionPerception", "The session's scenario as perceived.")
      .def_readonly("status", &SessionPerception::status, "SessionPerceptionStatus")
      .def_readonly("message", &SessionPerception::message, "why (empty when OK)")
      .def_readonly("scenario", &SessionPerception::scenario, "scene.Scenario as perceived")
      .def_readonly("grasps", &SessionPerception::grasps, "GraspSet per global object index")
      .def_readonly("trays", &SessionPerception::trays, "TrayPerception per recording")
      .def_readonly("seconds", &SessionPerception::seconds, "[s]");
  m.def("perceive_session", &perceiveSession, py::arg("session"),
        py::arg("options") = SessionPerceptionOptions{}, py::call_guard<py::gil_scoped_release>(),
        "Perception on every recording of the session (tags, cuboids, graspability).");

  py::class_<SessionPlanOptions>(m, "SessionPlanOptions", "Options of plan_session.")
      .def(py::init<>())
      .def_readwrite("perception", &SessionPlanOptions::perception, "SessionPerceptionOptions")
      .def_readwrite("grid_step", &SessionPlanOptions::grid_step, "[m]")
      .def_readwrite("threads", &SessionPlanOptions::threads, "0: all cores")
      .def_readwrite("ik", &SessionPlanOptions::ik, "pipeline.RegionIkOptions")
      .def_readwrite("sigma", &SessionPlanOptions::sigma, "[m]; < 0: the session's")
      .def_readwrite("task", &SessionPlanOptions::task,
                     "scene.PlanningTask overriding the session's task")
      .def("validate", &SessionPlanOptions::validate,
           "Empty string when valid, else what is wrong.");
  py::enum_<SessionPlan::Status>(m, "SessionPlanStatus")
      .value("PLANNED", SessionPlan::Status::kPlanned)
      .value("PARTIAL", SessionPlan::Status::kPartial)
      .value("NO_PLAN", SessionPlan::Status::kNoPlan)
      .value("PERCEPTION_FAILED", SessionPlan::Status::kPerceptionFailed);
  py::class_<SessionTimings>(m, "SessionTimings", "Stage wall times [s].")
      .def_readonly("perception_s", &SessionTimings::perception_s, "[s]")
      .def_readonly("regions_s", &SessionTimings::regions_s, "[s]")
      .def_readonly("plan_s", &SessionTimings::plan_s, "[s]");
  py::class_<pipeline::DroppedItem>(m, "DroppedItem",
                                    "Something asked for that the plan does not serve "
                                    "(pipeline/plan_document.h).")
      .def_property_readonly("kind",
                             [](const pipeline::DroppedItem& d) { return pipeline::toString(d.kind); },
                             "'grasp_groups' or 'uncovered_tray'")
      .def_readonly("tray_index", &pipeline::DroppedItem::tray_index, "into Scenario.trays")
      .def_readonly("round", &pipeline::DroppedItem::round, "-1: before planning")
      .def_readonly("object_ids", &pipeline::DroppedItem::object_ids, "the dropped grasp groups")
      .def_readonly("reason", &pipeline::DroppedItem::reason);
  py::class_<SessionPlan>(m, "SessionPlan", "perception, regions and the plan of a session.")
      .def_readonly("status", &SessionPlan::status, "SessionPlanStatus")
      .def_readonly("message", &SessionPlan::message, "why (empty when planned)")
      .def_readonly("perception", &SessionPlan::perception, "SessionPerception")
      .def_readonly("regions", &SessionPlan::regions, "region.RegionSet")
      .def_readonly("plan", &SessionPlan::plan, "pipeline.ScenarioPlan")
      .def_readonly("timings", &SessionPlan::timings, "SessionTimings")
      .def_readonly("dropped", &SessionPlan::dropped,
                    "list of DroppedItem: random bins' grasp groups reachable from no base "
                    "position, left out before planning (status PARTIAL when any)")
      .def_readonly("ik_name", &SessionPlan::ik_name, "the region IK used");
  m.def("plan_session", &planSession, py::arg("session"), py::arg("resources"),
        py::arg("options") = SessionPlanOptions{}, py::call_guard<py::gil_scoped_release>(),
        "The whole plan_session pipeline: perception, regions, the session's scheme.");
  m.def(
      "write_session_output",
      [](const std::string& out_dir, const io::Session& session, const SessionPlan& result,
         bool force) {
        OutputOptions output;
        output.force = force;
        writeSessionOutput(out_dir, session, result, output);
      },
      py::arg("out_dir"), py::arg("session"), py::arg("result"), py::arg("force") = false,
      py::call_guard<py::gil_scoped_release>(),
      "Writes plan.json, timings.json, plan.png, overlays/ and report.html into out_dir "
      "(atomically; an out_dir that is not a previous result is refused unless force).");
  m.def("session_summary", &sessionSummary, py::arg("result"),
        "The summary table plan_session prints.");
}

}  // namespace baseplan::python
