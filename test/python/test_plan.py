"""baseplan.plan on synthetic masks (independent references: brute-force distance fields,
permutations, hand-derived geometry, the Rayleigh distribution)."""

import itertools
import json
import math

import numpy as np
import pytest

import baseplan
from baseplan import plan, region

GRID = region.BaseGrid(origin_x=0.0, origin_y=0.0, step=0.02, nx=100, ny=60)


def disk(cx, cy, r, grid=GRID):
    c = grid.cell_centres()
    return ((c[:, 0] - cx) ** 2 + (c[:, 1] - cy) ** 2 <= r * r).astype(np.uint8)


def brute_force_radius(mask, grid=GRID):
    """step * (max over members of the distance to the nearest non-member centre - 1/2), with
    everything outside the grid a non-member (inscribed_circle.h's definition)."""
    img = grid.reshape(mask)
    padded = np.zeros((grid.ny + 2, grid.nx + 2), np.uint8)
    padded[1:-1, 1:-1] = img
    members = np.argwhere(padded == 1)
    others = np.argwhere(padded == 0)
    d = np.sqrt(((members[:, None, :] - others[None, :, :]) ** 2).sum(-1)).min(1)
    return grid.step * (d.max() - 0.5)


def test_mask_conversions():
    m = disk(0.6, 0.6, 0.3)
    img = GRID.reshape(m)
    assert img.shape == (GRID.ny, GRID.nx) and img.dtype == np.uint8
    # a (ny, nx) image and a bool array are accepted wherever a mask is
    c1 = plan.inscribed_circle(GRID, img)
    c2 = plan.inscribed_circle(GRID, m.astype(bool))
    assert c1.radius == c2.radius and c1.cell_count == int(m.sum())
    with pytest.raises(baseplan.InputError):
        plan.inscribed_circle(GRID, m[:-1])
    assert region.mask_count(m) == int(m.sum())
    xmin, xmax, ymin, ymax = GRID.extent()
    assert (xmin, xmax) == pytest.approx((-0.01, 1.99)) and ymax == pytest.approx(1.19)


def test_inscribed_circle_square_and_brute_force():
    img = np.zeros((GRID.ny, GRID.nx), np.uint8)
    img[20:31, 10:21] = 1  # 11 x 11 cells: centre cell 6 cells from the first non-member
    c = plan.inscribed_circle(GRID, img)
    assert c.found
    assert c.radius == pytest.approx(0.02 * 5.5)
    np.testing.assert_allclose(c.centre, GRID.cell_centre(GRID.index(15, 25)))
    for m in (disk(0.6, 0.6, 0.3), disk(0.6, 0.6, 0.3) & disk(0.9, 0.6, 0.3), disk(0.1, 0.1, 0.25)):
        assert plan.inscribed_circle(GRID, m).radius == pytest.approx(brute_force_radius(m))
    empty = plan.inscribed_circle(GRID, np.zeros(GRID.size(), np.uint8))
    assert not empty.found and empty.radius == 0


def three_trays():
    a, b, c = disk(0.6, 0.6, 0.3), disk(0.9, 0.6, 0.3), disk(1.7, 0.6, 0.2)
    return [plan.TrayMask(1, a, 0.0, [0]), plan.TrayMask(2, b, 0.0, [0]),
            plan.TrayMask(4, c, 0.0, [0])]


def test_intersections_are_ands_with_their_circles():
    trays = three_trays()
    res = plan.enumerate_intersections(GRID, [plan.TrayMask(t.tray_id, t.mask) for t in trays])
    by_trays = {tuple(i.trays): i for i in res.intersections}
    assert (1, 2) in by_trays and (2, 4) not in by_trays and (1, 4) not in by_trays
    ab = by_trays[(1, 2)]
    np.testing.assert_array_equal(ab.mask, trays[0].mask & trays[1].mask)
    assert ab.inscribed_radius == pytest.approx(brute_force_radius(ab.mask))
    assert ab.robust == (ab.inscribed_radius >= 0.1)


def test_plan_sequence_two_stops_and_route():
    start, goal = np.array([0.0, 0.6]), np.array([1.98, 0.6])
    p = plan.plan_sequence(GRID, three_trays(), start, goal, plan.StraightLineDistance(),
                           plan.PlanOptions(sigma=0.1))
    assert p.status == plan.Plan.Status.OK, p.message
    assert [s.trays for s in p.stops] == [[1, 2], [4]]
    pts = [start] + [s.position for s in p.stops] + [goal]
    length = sum(np.linalg.norm(b - a) for a, b in zip(pts, pts[1:]))
    assert p.route_length == pytest.approx(length)
    assert p.stops[0].inscribed_radius >= 0.1
    assert p.polyline.shape[1] == 2
    doc = json.loads(p.to_json())
    assert len(doc["stops"]) == 2 and doc["stops"][0]["trays"] == [1, 2]
    assert doc["route_length"] == pytest.approx(p.route_length)
    # with sigma above the lens' radius the pair is not robust: three stops
    p3 = plan.plan_sequence(GRID, three_trays(), start, goal, plan.StraightLineDistance(),
                            plan.PlanOptions(sigma=0.17))
    assert len(p3.stops) == 3


def test_order_stops_is_optimal_by_permutations(rng):
    pts = rng.random((7, 2)) * 3
    d = plan.StraightLineDistance().matrix(pts)
    np.testing.assert_allclose(d, np.linalg.norm(pts[:, None] - pts[None], axis=-1))
    route = plan.order_stops(d)
    best = min(
        itertools.permutations(range(5)),
        key=lambda o: plan.route_length(d, list(o)),
    )
    assert route.exact
    assert route.length == pytest.approx(plan.route_length(d, list(best)))


def test_minimum_exact_covers_by_brute_force():
    cands = [[1], [2], [3], [1, 2], [2, 3], [1, 3], [1, 2, 3], [3, 4], [4]]
    targets = [1, 2, 3, 4]
    res = plan.minimum_exact_covers(cands, targets)
    covers = []
    for k in range(1, 5):
        for combo in itertools.combinations(range(len(cands)), k):
            trays = [t for i in combo for t in cands[i]]
            if sorted(trays) == targets:
                covers.append(list(combo))
        if covers:
            break
    assert res.min_stops == len(covers[0]) == 2
    assert sorted(res.covers) == sorted(covers)


def test_most_robust_selection_by_brute_force():
    cands = [[1], [2], [3], [1, 2], [2, 3], [1, 2, 3]]
    radii = [0.3, 0.25, 0.3, 0.15, 0.2, 0.11]
    pos = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [0.5, 0.0], [1.5, 0.0], [1.0, 0.1]])
    start, goal = np.array([-1.0, 0.0]), np.array([3.0, 0.0])
    for budget in (1, 2, 3):
        o = plan.StopSelectionOptions()
        o.objective = plan.StopObjective.MOST_ROBUST
        o.cover.max_stops = budget
        s = plan.select_stops(cands, pos, [1, 2, 3], start, goal, plan.StraightLineDistance(), o,
                              radii)
        best = None
        for k in range(1, budget + 1):
            for combo in itertools.combinations(range(len(cands)), k):
                if sorted(t for i in combo for t in cands[i]) != [1, 2, 3]:
                    continue
                key = (-sum(radii[i] for i in combo) / k, k)
                if best is None or key < best[0]:
                    best = (key, sorted(combo))
        assert sorted(s.stops) == best[1], budget
        assert s.mean_radius == pytest.approx(-best[0][0])
    # The default objective: the fewest stops (the triple), whatever the radii.
    s = plan.select_stops(cands, pos, [1, 2, 3], start, goal, plan.StraightLineDistance())
    assert s.stops == [5]


def test_regular_scheme_all_equals_plan_on_the_and():
    objects = [disk(0.55, 0.6, 0.3), disk(0.65, 0.6, 0.3)]
    t1 = plan.TrayObjectMasks()
    t1.tray_id, t1.object_masks = 1, objects
    t2 = plan.TrayObjectMasks()
    t2.tray_id, t2.object_masks = 2, [disk(0.9, 0.6, 0.3), disk(0.95, 0.6, 0.3)]
    start, goal = np.array([0.0, 0.0]), np.array([1.9, 0.0])
    res = plan.run_regular_scheme(plan.Scheme.REG_ALL, GRID, [t1, t2], start, goal,
                                  plan.StraightLineDistance(), plan.PlanOptions(sigma=0.05))
    assert res.static_plan and len(res.rounds) == 2
    direct = plan.plan_sequence(
        GRID,
        [plan.TrayMask(1, objects[0] & objects[1], 0.0, [0, 1]),
         plan.TrayMask(2, t2.object_masks[0] & t2.object_masks[1], 0.0, [0, 1])],
        start, goal, plan.StraightLineDistance(), plan.PlanOptions(sigma=0.05))
    got = res.rounds[0].plan
    assert [s.trays for s in got.stops] == [s.trays for s in direct.stops]
    np.testing.assert_allclose(got.stops[0].position, direct.stops[0].position)
    assert res.average_robustness == pytest.approx(direct.mean_inscribed_radius())
    assert json.loads(res.to_json())["scheme"]
    assert plan.pairing_pick_order([np.array([[0, 0], [1, 0]]), np.array([[1, 0], [0, 0]])]) == [
        [0, 1], [1, 0]]


def test_monte_carlo_matches_rayleigh():
    """Predicate: graspable within R of the planned stop. P(|e| <= R) = 1 - exp(-R^2 / 2 s^2)."""
    p = plan.plan_sequence(GRID, [plan.TrayMask(1, disk(1.0, 0.6, 0.4), 0.0, [0])],
                           np.array([0.0, 0.0]), np.array([1.9, 0.0]),
                           plan.StraightLineDistance(), plan.PlanOptions(sigma=0.1))
    centre = p.stops[0].position.copy()
    R = 0.1
    calls = []

    def graspable(p_map, yaw, tray_id, obj):
        calls.append(tray_id)
        return float(np.linalg.norm(p_map - centre)) <= R

    o = plan.ExecutionCheckOptions()
    o.sigma, o.trials, o.seed = 0.1, 4000, 7
    check = plan.check_execution(p, graspable, o)
    s = 0.1 / math.sqrt(math.pi / 2)
    assert check.axis_std == pytest.approx(s)
    expected = 1 - math.exp(-R * R / (2 * s * s))
    tol = 4 * math.sqrt(expected * (1 - expected) / o.trials)
    assert abs(check.plan_success_centre - expected) < tol
    assert set(calls) == {1}
    assert check.stops[0].centre_ok_without_error


def test_floor_map_routes_around_an_obstacle():
    fm = plan.FloorMap(np.array([-1.0, -1.0]), np.array([3.0, 2.0]))
    fm.add_rect(plan.FloorRect(np.array([1.0, 0.5]), np.array([0.2, 0.8]), 0.0))
    a, b = np.array([0.0, 0.5]), np.array([2.0, 0.5])
    assert not fm.line_of_sight(a, b)
    path = fm.shortest_path(a, b)
    assert path.status == plan.FloorPath.Status.OK
    # must pass beyond the inflated rectangle's end: y >= 0.5 + 0.8 + 0.3 (or symmetric below)
    detour = 2 * math.hypot(1.0, 1.1)
    assert path.length >= detour - 0.1
    assert all(fm.is_free(v) for v in path.polyline)
    dist = plan.FloorMapDistance(fm)
    assert dist.matrix(np.array([a, b]))[0, 1] == pytest.approx(path.length)
    assert fm.occupancy().shape == (fm.ny, fm.nx)


def test_top_view_png(tmp_path):
    trays = three_trays()
    p = plan.plan_sequence(GRID, trays, np.array([0.0, 0.6]), np.array([1.98, 0.6]),
                           plan.StraightLineDistance())
    png = plan.render_top_view_png(GRID, [plan.TrayMask(t.tray_id, t.mask) for t in trays], p)
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    out = tmp_path / "plan.json"
    plan.write_plan_json(str(out), p)
    assert json.loads(out.read_text())["status"] == json.loads(p.to_json())["status"]


def brute_force_success(mask, x, sigma, grid=GRID):
    """The model of success_probability.h written out with math.erf: the Gaussian mass (per-axis
    std sigma / sqrt(pi / 2)) of every member cell's square around x."""
    s = sigma / math.sqrt(math.pi / 2)
    h = grid.step / 2
    c = grid.cell_centres()[mask.astype(bool)]
    k = 1 / (s * math.sqrt(2))
    erf = np.vectorize(math.erf)
    mx = 0.5 * (erf((c[:, 0] + h - x[0]) * k) - erf((c[:, 0] - h - x[0]) * k))
    my = 0.5 * (erf((c[:, 1] + h - x[1]) * k) - erf((c[:, 1] - h - x[1]) * k))
    return float((mx * my).sum())


def test_success_map_against_the_cell_sum():
    m = disk(0.5, 0.5, 0.22) | disk(0.8, 0.45, 0.12)
    o = plan.SuccessModelOptions()
    o.sigma = 0.1
    p = plan.success_map(GRID, m, o)
    assert p.shape == (GRID.ny, GRID.nx)
    for ix, iy in ((25, 25), (40, 22), (10, 25), (60, 30)):
        x = GRID.cell_centre(GRID.index(ix, iy))
        assert p[iy, ix] == pytest.approx(brute_force_success(m, x, 0.1), abs=2e-6)
    box = plan.bounding_box(GRID, m)
    x = np.array([0.513, 0.487])
    assert plan.success_probability_at(GRID, m, box, x, o) == pytest.approx(
        brute_force_success(m, x, 0.1), abs=1e-12)
    # clearance: the distance to the nearest non-member square, at most the inscribed radius
    c = plan.inscribed_circle(GRID, m)
    assert 0 < plan.clearance(GRID, m, c.centre) <= c.radius + 1e-12


def test_plan_reports_success_and_expected_time():
    masks = [disk(0.4, 0.6, 0.3), disk(0.85, 0.6, 0.3), disk(1.6, 0.6, 0.25)]
    trays = [plan.TrayMask(i + 1, m, 0.0, [0]) for i, m in enumerate(masks)]
    opts = plan.PlanOptions(0.1)
    p = plan.plan_sequence(GRID, trays, [0.0, 0.0], [2.0, 0.0], plan.StraightLineDistance(), opts)
    assert p.status == plan.Plan.Status.OK
    assert p.rule == plan.AcceptanceRule.RADIUS
    assert p.objective == plan.StopObjective.SHORTEST_ROUTE
    prod = 1.0
    for st in p.stops:
        x = p.intersections.intersections[st.intersection]
        assert st.p_success == pytest.approx(brute_force_success(x.mask, st.position, 0.1), abs=1e-9)
        assert st.p_max >= st.p_centre - 2e-6
        prod *= st.p_success
    assert p.success == pytest.approx(prod)
    t = p.expected_time
    assert t.total() == pytest.approx(p.route_length / 0.5 + sum(17 + 30 * (1 - s.p_success)
                                                                 for s in p.stops))
    j = json.loads(p.to_json())
    assert j["success"]["rule"] == "radius" and j["objective"]["name"] == "fewest_stops"
    assert j["stops"][0]["p_success"] == pytest.approx(p.stops[0].p_success)
    assert j["cover_search"]["truncated"] is False
    # the probability rule at 0.95 with stops at the argmax: every stop at least 0.95
    opts.intersections.rule = plan.AcceptanceRule.PROBABILITY
    opts.intersections.p_min = 0.95
    opts.intersections.placement = plan.StopPlacement.MAX_PROBABILITY
    q = plan.plan_sequence(GRID, trays, [0.0, 0.0], [2.0, 0.0], plan.StraightLineDistance(), opts)
    assert all(st.p_success >= 0.95 for st in q.stops)
    assert json.loads(q.to_json())["success"]["p_min"] == 0.95
