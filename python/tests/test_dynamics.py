"""aba, crba, rnea and the rest from Python against `freefloat eval --json` on the shipped
models: the same library underneath, so aba, crba and rnea agree to the last bit, the rest
to 1e-14."""

import json
import re
import subprocess
import sys

import numpy as np
import pytest

import freefloat as ff
from conftest import SOURCE, cli_path, run_cli

# Each shipped URDF on the root it is used with, and the SRs on the others too.
MODELS = [
    ("space_robot_planar.urdf", "planar"),
    ("space_robot_planar.urdf", "fixed"),
    ("space_robot_spatial.urdf", "floating"),
    ("space_robot_spatial.urdf", "fixed"),
    ("planar_platform.urdf", "fixed"),
    ("planar_testbed.urdf", "fixed"),
    ("spatial_testbed.urdf", "fixed"),
]


def random_state(model, rng):
    q = rng.uniform(-1.0, 1.0, model.nq)
    for joint in model.joints:
        if joint["type"] == "floating":  # x y z qx qy qz qw: a unit quaternion
            k = joint["idx_q"] + 3
            q[k : k + 4] /= np.linalg.norm(q[k : k + 4])
    return q, rng.uniform(-1.0, 1.0, model.nv), rng.uniform(-1.0, 1.0, model.nv)


def text(x):
    return ",".join(repr(float(value)) for value in x)  # repr round-trips a double


def assert_close(actual, expected, tolerance=1e-14):
    actual, expected = np.asarray(actual), np.asarray(expected)
    assert actual.shape == expected.shape
    scale = max(1.0, float(np.max(np.abs(expected), initial=0.0)))
    assert float(np.max(np.abs(actual - expected), initial=0.0)) <= tolerance * scale


@pytest.mark.parametrize("urdf,root", MODELS)
def test_dynamics_match_eval(urdf, root):
    path = SOURCE / "models" / urdf
    model = ff.load_urdf(str(path), root=root)
    data = ff.Data(model)
    q, v, tau = random_state(model, np.random.default_rng(17))
    out = json.loads(
        run_cli("eval", path, "--base", root, "--q", text(q), "--v", text(v), "--tau", text(tau), "--json").stdout
    )
    assert (model.name, model.nq, model.nv) == (out["model"], out["nq"], out["nv"])
    assert [(j["name"], j["type"], j["idx_q"], j["idx_v"]) for j in model.joints] == [
        (j["name"], j["type"], j["idx_q"], j["idx_v"]) for j in out["joints"]
    ]
    assert model.total_mass == pytest.approx(out["mass"], rel=1e-15)
    # eval renormalises a quaternion (to the last bits): evaluate where it did.
    assert_close(out["q"], q, tolerance=1e-15)
    q = np.array(out["q"])

    # The same compiled functions at the same doubles: bitwise.
    qdd = ff.aba(model, data, q, v, tau)
    np.testing.assert_array_equal(qdd, out["qdd"])
    np.testing.assert_array_equal(ff.crba(model, data, q), out["M"])
    np.testing.assert_array_equal(ff.nonlinear_effects(model, data, q, v), out["nle"])
    np.testing.assert_array_equal(ff.generalized_gravity(model, data, q), out["gravity_torque"])
    assert_close(ff.passive_forces(model, q, v), out["tau_passive"])
    assert_close(ff.center_of_mass(model, data, q), out["com"])
    linear, angular = ff.momentum(model, data, q, v)
    assert_close(linear, out["momentum"]["linear"])
    assert_close(angular, out["momentum"]["angular"])
    assert ff.kinetic_energy(model, data, q, v) == pytest.approx(out["energy"]["kinetic"], rel=1e-14, abs=1e-14)
    assert ff.potential_energy(model, data, q) == pytest.approx(out["energy"]["potential"], rel=1e-14, abs=1e-14)
    # RNEA: n at zero acceleration (eval's n is RNEA's), and back to tau from ABA's qdd (to M's
    # conditioning: the testbed's tiny sensor bodies make it ~1e5).
    np.testing.assert_array_equal(ff.rnea(model, data, q, v, np.zeros(model.nv)), out["nle"])
    assert_close(ff.rnea(model, data, q, v, qdd), tau, tolerance=1e-9)


def test_jacobians_agree_with_finite_differences():
    model = ff.load_urdf(str(SOURCE / "models/space_robot_spatial.urdf"), root="fixed")
    data = ff.Data(model)
    q = np.random.default_rng(3).uniform(-1.0, 1.0, model.nq)
    frame = model.frame_names[-1]
    J = ff.frame_jacobian(model, data, q, frame, reference="local_world_aligned")
    assert J.shape == (6, model.nv)
    np.testing.assert_array_equal(J, ff.frame_jacobian(model, data, q, model.frame_id(frame)))
    Jcom = ff.center_of_mass_jacobian(model, data, q)
    h = 1e-6
    for k in range(model.nv):
        dq = np.zeros(model.nq)
        dq[k] = h
        dp = (ff.frame_placement(model, data, q + dq, frame) - ff.frame_placement(model, data, q - dq, frame)) / (2 * h)
        np.testing.assert_allclose(J[3:, k], dp[:3, 3], atol=1e-8)
        dc = (ff.center_of_mass(model, data, q + dq) - ff.center_of_mass(model, data, q - dq)) / (2 * h)
        np.testing.assert_allclose(Jcom[:, k], dc, atol=1e-8)
    assert ff.joint_jacobians(model, data, q).shape == (6, model.nv)


def test_inputs_of_other_layouts_and_wrong_sizes():
    model = ff.load_urdf(str(SOURCE / "models/space_robot_planar.urdf"), root="planar")
    data = ff.Data(model)
    q = np.linspace(-0.5, 0.5, 2 * model.nq)[::2]  # strided: converted, same numbers
    v = list(np.linspace(0.1, 0.3, model.nv))
    tau = np.arange(model.nv)  # integers: converted
    np.testing.assert_array_equal(
        ff.aba(model, data, q, v, tau), ff.aba(model, data, q.copy(), np.array(v), tau.astype(float))
    )
    with pytest.raises(ValueError, match=rf"q: expected {model.nq} numbers \(nq = {model.nq}\), got 2"):
        ff.aba(model, data, np.zeros(2), v, tau)
    other = ff.Data(ff.load_urdf(str(SOURCE / "models/spatial_testbed.urdf")))
    with pytest.raises(ValueError, match="data: made for another model"):
        ff.crba(model, other, q)
    with pytest.raises(ValueError, match="frame 'nope' is not in model"):
        ff.frame_jacobian(model, data, q, "nope")


def test_results_are_new_arrays():
    model = ff.load_urdf(str(SOURCE / "models/planar_testbed.urdf"))
    data = ff.Data(model)
    q, v, tau = random_state(model, np.random.default_rng(5))
    first = ff.aba(model, data, q, v, tau)
    kept = first.copy()
    ff.aba(model, data, -q, v, tau)
    np.testing.assert_array_equal(first, kept)


def test_model_summary():
    model = ff.load_urdf(str(SOURCE / "models/space_robot_spatial.urdf"), root="floating")
    assert model.joints[0]["name"] == "root" and model.joints[0]["type"] == "floating"
    np.testing.assert_array_equal(model.neutral_configuration()[3:7], [0, 0, 0, 1])
    np.testing.assert_array_equal(model.gravity, [0, 0, -9.81])
    np.testing.assert_array_equal(model.with_gravity([0, 0, 0]).gravity, [0, 0, 0])
    assert model.body_id("no such body") is None
    assert model.body_names[model.body_id(model.body_names[1])] == model.body_names[1]
    assert "nq 13" in repr(model) or f"nq {model.nq}" in repr(model)


def test_import_needs_no_numpy():
    # CI's version check may run under a python3 without numpy: only arrays need it.
    code = "import sys; sys.modules['numpy'] = None; import freefloat; print(freefloat.__version__)"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == ff.__version__
    project = re.search(r"project\(freefloat VERSION (\S+)", (SOURCE / "CMakeLists.txt").read_text())
    assert ff.__version__ == project.group(1)


def test_the_benchmark_script_runs():
    # bench/python_aba.py, docs/benchmarks.md "From Python": that it runs, not how fast.
    cli = cli_path()
    result = subprocess.run([sys.executable, SOURCE / "bench/python_aba.py", "--quick", "--cli", cli],
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert "spatial_testbed: nq 19, nv 19" in result.stdout
    assert "numpy float64 arrays (read in place)" in result.stdout
