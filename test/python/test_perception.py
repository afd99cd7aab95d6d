"""baseplan.perception on numpy arrays: depth I/O, back-projection, the renderer, cuboid fitting,
graspability, AprilTag detection / pose / tray localisation, OctoMap."""

import numpy as np
import pytest

import baseplan
from baseplan import perception as pc

K = pc.CameraIntrinsics(320, 240, 300.0, 300.0, 159.5, 119.5)


def top_camera(height=0.6):
    return pc.look_at(np.array([0.0, 0.0, height]), np.zeros(3), np.array([1.0, 0.0, 0.0]))


def test_depth_round_trip_and_back_projection(tmp_path):
    depth = np.full((K.height, K.width), 0.8, np.float32)
    depth[10:20, 30:50] = np.nan
    depth[100, 100] = 1.2345
    path = tmp_path / "d.png"
    pc.save_depth_png16(str(path), depth)
    back = pc.load_depth(str(path))
    assert back.dtype == np.float32 and back.shape == depth.shape
    assert np.isnan(back[15, 40]) and pc.count_valid_depth(back) == depth.size - 200
    np.testing.assert_allclose(back[100, 100], 1.2345, atol=0.0005)
    pts = pc.back_project_depth(depth, K)
    assert pts.shape == (K.height, K.width, 3) and pts.dtype == np.float32
    v, u = 200, 7
    z = 0.8
    np.testing.assert_allclose(pts[v, u], [(u - K.cx) * z / K.fx, (v - K.cy) * z / K.fy, z],
                               rtol=1e-6)
    assert np.isnan(pts[15, 40]).all()
    valid = pc.back_project_valid_depth(depth, K)
    assert valid.shape == (depth.size - 200, 3)
    with pytest.raises(baseplan.InputError):
        pc.check_depth_image(depth.astype(np.float64), K)
    with pytest.raises(baseplan.InputError):
        pc.check_depth_image(depth[:, :100], K)
    # a strided (non-contiguous) view is accepted (copied)
    assert pc.count_valid_depth(np.asfortranarray(depth)) == pc.count_valid_depth(depth)


def render_box_grid():
    scene = pc.RenderScene()
    tray = pc.TrayGeometry()
    pc.add_tray(scene, np.eye(4), tray)
    size = np.array([0.06, 0.04, 0.05])
    ids = pc.add_box_grid(scene, np.eye(4), tray, 2, 2, size, 0.02)
    r = pc.render_depth(scene, K, top_camera())
    return r, tray, size, ids


def test_render_depth_outputs_share_their_buffer():
    r, tray, size, ids = render_box_grid()
    d = r.depth
    assert d.dtype == np.float32 and d.shape == (K.height, K.width)
    assert np.shares_memory(d, r.depth)  # no copy: both views of the C++ image
    assert r.ids.dtype == np.int32
    # the camera is 0.6 m above the tray floor: box tops (0.05 m) at 0.55 m, wall tops at 0.5 m
    assert set(ids) <= set(np.unique(r.ids).tolist())
    tops = d[np.isin(r.ids, ids)]
    assert np.nanmin(tops) == pytest.approx(0.55, abs=1e-4)
    assert np.nanmin(d) == pytest.approx(0.5, abs=1e-4)
    assert r.hit_pixels == int(np.isfinite(d).sum())


def test_fit_cuboids_recovers_the_rendered_boxes():
    r, tray, size, ids = render_box_grid()
    res = pc.fit_cuboids(r.depth, K, top_camera(), tray.inner_size())
    assert res.status == pc.CuboidFitStatus.OK, res.message
    assert len(res.cuboids) == 4
    truth = sorted(
        [b.X_WorldBox[:3, 3] for b in r.scene.boxes if b.id >= pc.FIRST_PART_ID],
        key=lambda p: (round(p[0], 3), round(p[1], 3)),
    )
    for c, p in zip(res.cuboids, truth):
        np.testing.assert_allclose(np.sort(c.size[:2]), np.sort(size[:2]), atol=0.005)
        assert c.size[2] == pytest.approx(size[2], abs=0.005)
        np.testing.assert_allclose(c.X_TrayBox[:2, 3], p[:2], atol=0.005)


def test_graspability_methods_agree_and_poses_follow_the_convention():
    scene = pc.RenderScene()
    tray = pc.TrayGeometry()
    pc.add_tray(scene, np.eye(4), tray)
    pile = pc.PileOptions()
    pile.part_count, pile.seed = 12, 3
    assert pc.add_random_pile(scene, np.eye(4), tray, pile) > 0
    depth = pc.render_depth(scene, K, top_camera()).depth
    o = pc.GraspabilityOptions()
    o.roi_rect = (40, 30, 240, 180)
    fast = pc.evaluate_graspability(depth, K, o)
    o.method = pc.GraspabilityOptions.Method.FILTER_2D
    ref = pc.evaluate_graspability(depth, K, o)
    assert fast.status == pc.GraspabilityResult.Status.OK, fast.message
    assert len(fast.grasps) > 0
    assert [(g.u, g.v, g.theta, g.level) for g in fast.grasps] == [
        (g.u, g.v, g.theta, g.level) for g in ref.grasps
    ]
    for g in fast.grasps[:10]:
        assert 40 <= g.u < 280 and 30 <= g.v < 210
        X = pc.grasp_pose_in_camera(K, g.u, g.v, g.theta, g.cut_depth + o.hand.insertion_depth)
        np.testing.assert_allclose(g.X_CameraGrasp, X, atol=1e-12)
        np.testing.assert_allclose(X[:3, 0], [0, 0, 1], atol=1e-12)  # approach along optical z
    union = pc.unite_grasp_sets([pc.GraspCapture(fast.grasps, top_camera())], "bin")
    assert 0 < len(union) <= len(fast.grasps)
    overlay = pc.draw_graspability_overlay(depth, fast, o.hand)
    assert overlay.shape == (K.height, K.width, 3) and overlay.dtype == np.uint8
    mask = np.zeros((K.height, K.width), np.uint8)
    o.roi_mask = mask  # all zero: no grasp centre allowed
    assert pc.evaluate_graspability(depth, K, o).grasps == []


def test_tags_detection_pose_and_tray_localisation():
    X1 = baseplan.to_isometry([-0.08, 0.0, 0.5, np.pi, 0.0, 0.0])
    X2 = baseplan.to_isometry([0.09, 0.02, 0.55, np.pi + 0.2, 0.1, 0.3])
    render = pc.render_tags([pc.TagPlacement(3, 0.08, X1), pc.TagPlacement(7, 0.06, X2)], K)
    img = render.image
    assert img.dtype == np.uint8 and img.shape == (K.height, K.width)
    dets = pc.TagDetector().detect(img)
    assert [d.id for d in dets] == [3, 7]
    for d, truth in zip(dets, render.tags):
        assert d.corners.shape == (4, 2)
        np.testing.assert_allclose(d.corners, truth.corners, atol=1.0)
    opts = pc.TagPoseOptions()
    opts.tag_size = 0.08
    pose = pc.estimate_tag_pose(dets[0], K, opts)
    np.testing.assert_allclose(pose.X_CameraTag[:3, 3], X1[:3, 3], atol=0.01)
    X_TagTray = baseplan.to_isometry([0.1, -0.05, 0.0, 0, 0, 0.5])
    loc = pc.TrayLocalizer({3: pc.TrayTag(0.08, X_TagTray)}).localize(dets, K, np.eye(4))
    assert loc.ok and loc.unknown_ids == [7]
    np.testing.assert_allclose(loc.X_CameraTray[:3, 3], (X1 @ X_TagTray)[:3, 3], atol=0.01)
    none = pc.TrayLocalizer({5: pc.TrayTag(0.08, np.eye(4))}).localize(dets, K, np.eye(4))
    assert none.status == pc.TrayLocalization.Status.UNKNOWN_TAG_ID
    # Refined on the image's pixels: at least as close to the truth, in both entry points.
    fine = pc.estimate_tag_pose(dets[0], K, opts, img)
    assert fine.image_used and fine.image.ok, fine.image.message
    assert (np.linalg.norm(fine.X_CameraTag[:3, 3] - X1[:3, 3])
            <= np.linalg.norm(pose.X_CameraTag[:3, 3] - X1[:3, 3]) + 2e-4)
    direct = pc.refine_tag_pose_on_image(img, 3, 0.08, pose.X_CameraTag, K)
    np.testing.assert_allclose(direct.X_CameraTag, fine.X_CameraTag, atol=1e-9)
    loc_img = pc.TrayLocalizer({3: pc.TrayTag(0.08, X_TagTray)}).localize(
        dets, K, np.eye(4), image=img)
    assert loc_img.ok and loc_img.tag_poses[0].image.ok
    np.testing.assert_allclose(loc_img.X_CameraTray[:3, 3], (X1 @ X_TagTray)[:3, 3], atol=0.003)
    blank = np.full_like(img, 128)
    assert (pc.refine_tag_pose_on_image(blank, 3, 0.08, X1, K).status
            == pc.TagImageRefinement.Status.LOW_CONTRAST)


def test_octomap_from_a_plane(tmp_path):
    k = pc.CameraIntrinsics(64, 48, 50.0, 50.0, 31.5, 23.5)
    depth = np.full((48, 64), 1.0, np.float32)
    o = pc.OctoMapOptions()
    o.resolution = 0.05
    b = pc.OctoMapBuilder(o)
    assert b.insert_depth(depth, k, np.eye(4)) == 64 * 48
    assert b.is_occupied(np.array([0.0, 0.0, 1.01]))
    assert b.is_known(np.array([0.0, 0.0, 0.5])) and not b.is_occupied(np.array([0.0, 0.0, 0.5]))
    path = tmp_path / "plane.bt"
    b.save(str(path))
    assert pc.octree_leaf_count(str(path)) > 0
    with pytest.raises(baseplan.InputError):
        pc.octree_leaf_count(str(tmp_path / "missing.bt"))


def test_silence_library_messages_stops_pcls_ransac_flood():
    # Collinear points: PCL's RANSAC prints one "collinear" line per sample on stderr, and
    # fit_plane reports no plane. Each run in a fresh interpreter (the setting is process-wide),
    # stderr read at the file descriptor (PCL writes there, not through sys.stderr).
    import subprocess
    import sys
    code = ("import numpy as np\n"
            "from baseplan import perception as pc\n"
            "{silence}"
            "pts = np.stack([np.linspace(0, 1, 50), np.zeros(50), np.ones(50)], axis=1)\n"
            "r = pc.fit_plane(pts)\n"
            "print(r.found, r.message)\n")
    runs = {}
    for name, silence in (("loud", ""), ("silenced", "pc.silence_library_messages()\n")):
        p = subprocess.run([sys.executable, "-c", code.format(silence=silence)],
                           capture_output=True, text=True, timeout=120)
        assert p.returncode == 0, p.stderr[-2000:]
        assert p.stdout.strip() == "False RANSAC found no plane"
        runs[name] = p.stderr
    assert runs["loud"].count("collinear") >= 100
    assert runs["silenced"] == ""
