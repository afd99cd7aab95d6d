// query_reachability: the paper's IK query. Prints, as JSON, the voxel of a gripper pose and every
// configuration stored in it (joint values and FK pose), optionally over the ±1 neighbourhood and
// refined to the exact pose. The robot is the one the database was built for: its torso height
// is read from the file (--torso only to insist on one) and the URDF defaults to the bundled
// Fetch's (an absolute path set at build time); the file's robot record is then checked against
// it (a database of another robot is refused, exit 3).

#include <iostream>
#include <nlohmann/json.hpp>

#include "baseplan/common/error.h"
#include "baseplan/common/pose.h"
#include "baseplan/robot/arm_chain.h"
#include "baseplan/ik/ceres_refine.h"
#include "baseplan/reach/reachability_db.h"
#include "baseplan/robot/kinematics.h"
#include "baseplan/robot/robot_model.h"
#include "cli/cli.h"

int main(int argc, char** argv) {
  CLI::App app{
      "Queries the reachability database with a gripper pose (x y z roll pitch yaw in the "
      "database frame, base_link) and prints the configurations of its voxel as JSON.",
      "query_reachability"};
  std::string db_path, urdf = BASEPLAN_BUNDLED_FETCH_URDF;
  std::vector<double> pose;
  double torso = 0.0;
  std::string robot_description;
  bool neighbours = false, refine = false, quiet = false;
  app.add_option("--db", db_path, "reachability database file")->required();
  app.add_option("--urdf", urdf, "robot URDF the database was built for (its hash is checked)")
      ->capture_default_str();
  app.add_option("--robot", robot_description,
                 "robot description YAML (default: robot.yaml beside the URDF, else Fetch's names)");
  auto* torso_option =
      app.add_option("--torso", torso,
                     "torso height [m] (default: the one the database records; another value is "
                     "refused as another robot)")
          ->check(baseplan::cli::kFinite);
  app.add_option("--pose", pose, "x y z [m] roll pitch yaw [rad]")
      ->required()
      ->expected(6)
      ->check(baseplan::cli::finiteIn(-1000, 1000));
  app.add_flag("--neighbours", neighbours, "also the 3^6 - 1 neighbouring voxels");
  app.add_flag("--refine", refine,
               "refine every configuration to the exact pose with Ceres (joint limits respected)");
  baseplan::cli::addQuietFlag(app, quiet);
  baseplan::cli::setExample(app,
                            "query_reachability --db /tmp/fetch.bpdb --pose 0.7 0 0.9 0 0 0 --neighbours");
  return baseplan::cli::run(app, argc, argv, [&] {
    if (torso_option->count() == 0)
      torso = baseplan::reach::ReachabilityDb::recordedTorsoHeight(db_path);
    const auto model = baseplan::cli::loadRobotWithTorso(urdf, torso, robot_description);
    if (!quiet)
      std::cerr << "query_reachability: database " << db_path << ", robot " << urdf
                << ", torso " << torso << " m\n";
    const auto db = baseplan::reach::ReachabilityDb::load(db_path, model);
    const baseplan::Pose6 target{pose[0], pose[1], pose[2], pose[3], pose[4], pose[5]};
    const Eigen::Isometry3d X_BaseTarget = baseplan::toIsometry(target);
    const auto coords = db->voxelGrid().coordsOf(target);

    std::vector<baseplan::reach::ConfigIndex> configs;
    if (neighbours) {
      configs = db->queryNeighbourhood(X_BaseTarget);
    } else {
      const auto span = db->query(X_BaseTarget);
      configs.assign(span.begin(), span.end());
    }
    nlohmann::json out;
    out["frame"] = model->links()[model->rootLink()].name;
    out["tip"] = model->links()[model->tipLink()].name;
    out["pose"] = pose;
    out["voxel"] = {{"coords", coords.c},
                    {"lower", db->voxelGrid().lowerCorner(coords)},
                    {"upper", db->voxelGrid().upperCorner(coords)}};
    out["neighbours"] = neighbours;
    out["joint_names"] = model->armJointNames();
    out["count"] = configs.size();
    nlohmann::json list = nlohmann::json::array();
    const baseplan::robot::ArmChain chain(*model);
    int converged = 0;
    for (const auto index : configs) {
      const Eigen::VectorXd q = db->configuration(index);
      const baseplan::Pose6 fk = baseplan::fromIsometry(baseplan::robot::tipPose(*model, q));
      nlohmann::json entry = {{"index", index},
                              {"q", std::vector<double>(q.data(), q.data() + q.size())},
                              {"fk_pose", fk.asArray()}};
      if (refine) {
        const auto r = baseplan::ik::refineIk(chain, X_BaseTarget, q);
        converged += r.converged();
        const baseplan::Pose6 rfk = baseplan::fromIsometry(baseplan::robot::tipPose(*model, r.q));
        entry["refined"] = {{"status", baseplan::ik::toString(r.status)},
                            {"q", std::vector<double>(r.q.data(), r.q.data() + r.q.size())},
                            {"fk_pose", rfk.asArray()},
                            {"position_error", r.position_error},
                            {"orientation_error", r.orientation_error}};
      }
      list.push_back(entry);
    }
    if (refine) out["refined_converged"] = converged;
    out["configurations"] = list;
    std::cout << out.dump() << std::endl;
    return 0;
  });
}
