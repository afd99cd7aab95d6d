#!/usr/bin/env python3
"""Plans the demo scenario (the paper's first experiment, data/scenarios/paper_exp1.yaml) with the
baseplan Python package and plots the base regions, stops and route to a PNG (matplotlib, Agg).

    python bindings/python/examples/plan_demo.py --out plan_demo.png
    python bindings/python/examples/plan_demo.py --db ~/.cache/baseplan/fetch_paper.bpdb

Pipeline: scenario -> robot model -> reachability database (loaded, or built in memory) ->
collision scene -> model-based grasps -> base regions per object and tray -> plan (intersections,
inscribed circles, fewest stops, shortest route around the workbench) -> plot.
"""

import argparse
import math
import pathlib
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402

from baseplan import ik, plan, reach, region, scene  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[3]
COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:pink"]


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default=str(ROOT / "data" / "scenarios" / "paper_exp1.yaml"))
    ap.add_argument("--db", help="reachability database file (built in memory when absent)")
    ap.add_argument("--db-step", type=float, default=0.5, help="in-memory DB joint step [rad]")
    ap.add_argument("--db-xyz", type=float, default=0.1, help="in-memory DB voxel size [m]")
    ap.add_argument("--db-rpy", type=float, default=0.26, help="in-memory DB voxel angle [rad]")
    ap.add_argument("--ik", choices=["query", "neighbourhood", "filtered"], default="neighbourhood",
                    help="IK query: the grasp's voxel, its 3^6 neighbourhood, or the neighbourhood "
                    "filtered to one voxel size around the grasp")
    ap.add_argument("--grid-step", type=float, default=0.02, help="base grid step [m]")
    ap.add_argument("--sigma", type=float, help="positioning uncertainty [m] (default: scenario's)")
    ap.add_argument("--out", default="plan_demo.png", help="PNG to write")
    return ap.parse_args(argv)


def rectangle(X, length, width):
    """Corners (4, 2) of a length x width rectangle centred at the 4x4 pose X (Map xy)."""
    c = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]]) * [length / 2, width / 2]
    return c @ X[:2, :2].T + X[:2, 3]


def compute(args):
    t0 = time.perf_counter()
    sc = scene.load_scenario(args.scenario)
    model = scene.load_scenario_robot(sc)
    if args.db:
        db = reach.ReachabilityDb.load(args.db, model)
    else:
        db, _ = reach.ReachabilityDb.build(
            model, reach.DbBuildOptions(args.db_step, args.db_xyz, args.db_rpy))
    print(f"database: {db.pose_count} configurations in {db.voxel_count} voxels")
    checker = scene.make_collision_scene(model, sc, db.joint_grid.size())
    # Top-down grasps sit at the RPY singularity pitch = pi/2 where single voxels are sparse, so
    # the default queries the voxel's neighbourhood (see region/filtered_ik.h).
    if args.ik == "query":
        solver = ik.DbIkQuery(db)
    elif args.ik == "neighbourhood":
        solver = ik.DbIkQuery(db, True)
    else:
        solver = ik.FilteredIk(ik.DbIkQuery(db, True), model, db.voxel_grid.xyz_resolution,
                                   db.voxel_grid.rpy_resolution)
    options = region.RegionOptions()
    options.grid_step = args.grid_step
    options.reach_radius = db.max_horizontal_reach
    regions = region.compute_regions(sc, scene.model_based_grasps(sc), solver, checker, options)
    print(f"regions: {regions.status.name} in {regions.seconds:.2f} s "
          f"{regions.message}")

    targets = []
    for t in regions.trays:
        if t.tray in sc.target_tray_indices():
            targets.append(plan.TrayMask(t.tray, t.mask, t.yaw, list(t.target_objects)))
    grid = regions.grid
    start, goal = np.array(sc.start[:2]), np.array(sc.goal[:2])
    # Floor map around everything, with the tables as obstacles (inflated by the base radius).
    lo = np.minimum([grid.origin_x, grid.origin_y], np.minimum(start, goal)) - 1.0
    hi = np.maximum([grid.origin_x + grid.step * grid.nx, grid.origin_y + grid.step * grid.ny],
                    np.maximum(start, goal)) + 1.0
    floor = plan.FloorMap(lo, hi)
    for table in sc.tables:
        floor.add_rect(plan.FloorRect(table.X_MapTable[:2, 3], np.asarray(table.size) / 2,
                                      math.atan2(table.X_MapTable[1, 0], table.X_MapTable[0, 0])))
    sigma = args.sigma if args.sigma is not None else sc.sigma
    result = plan.plan_sequence(grid, targets, start, goal, plan.FloorMapDistance(floor),
                                plan.PlanOptions(sigma=sigma))
    print(f"plan: {result.status.name}, {len(result.stops)} stops, route "
          f"{result.route_length:.2f} m ({time.perf_counter() - t0:.1f} s) {result.message}")
    for k, stop in enumerate(result.stops):
        names = [sc.trays[i].id for i in stop.trays]
        print(f"  stop {k + 1}: ({stop.position[0]:.2f}, {stop.position[1]:.2f}) trays "
              f"{', '.join(names)}, inscribed radius {stop.inscribed_radius:.3f} m")
    return sc, regions, result


def draw(sc, regions, result, out):
    grid = regions.grid
    fig, ax = plt.subplots(figsize=(7, 9))
    extent = grid.extent()
    for k, t in enumerate(regions.trays):
        colour = matplotlib.colors.to_rgba(COLOURS[k % len(COLOURS)])
        img = grid.reshape(t.mask).astype(float)
        rgba = np.zeros(img.shape + (4,))
        rgba[..., :3] = colour[:3]
        rgba[..., 3] = 0.45 * img
        ax.imshow(rgba, origin="lower", extent=extent, interpolation="nearest")
        tray = sc.trays[t.tray]
        corners = rectangle(tray.X_MapTray, tray.size[0], tray.size[1])
        ax.add_patch(Polygon(corners, closed=True, fill=False, edgecolor=colour, lw=1.5))
        ax.text(*tray.X_MapTray[:2, 3], tray.id, ha="center", va="center", fontsize=8)
    for table in sc.tables:
        corners = rectangle(table.X_MapTable, table.size[0], table.size[1])
        ax.add_patch(Polygon(corners, closed=True, fill=True, alpha=0.15, color="grey"))
    if len(result.polyline):
        ax.plot(result.polyline[:, 0], result.polyline[:, 1], "k--", lw=1, label="route")
    for k, stop in enumerate(result.stops):
        ax.add_patch(Circle(stop.position, stop.inscribed_radius, fill=False, color="red"))
        ax.plot(*stop.position, "r+", ms=10)
        ax.annotate(f"stop {k + 1}", stop.position, textcoords="offset points", xytext=(6, 6),
                    color="red", fontsize=8)
    ax.plot(*result.start, "go", label="start")
    ax.plot(*result.goal, "rs", label="goal")
    ax.set_aspect("equal")
    ax.set_xlabel("Map x [m]")
    ax.set_ylabel("Map y [m]")
    ax.set_title(f"{sc.name}: {len(result.stops)} stops, route {result.route_length:.2f} m")
    ax.legend(loc="lower right", fontsize=8)
    pts = np.array([result.start, result.goal, [extent[0], extent[2]], [extent[1], extent[3]]])
    lo, hi = pts.min(0) - 0.3, pts.max(0) + 0.3
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    print(f"wrote {out}")


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    sc, regions, result = compute(args)
    draw(sc, regions, result, args.out)
    return 0 if result.status == plan.Plan.Status.OK else 4


if __name__ == "__main__":
    sys.exit(main())
