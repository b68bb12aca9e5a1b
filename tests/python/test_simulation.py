"""vmsim.Simulation: a control law written in numpy, stepped from Python, against the
built-in one; the state's numbers against independent computations; bad input."""

import numpy as np
import pytest

import vmsim
from conftest import disagreements

# The built-in dls law's parameters in these configs: lambda = controller.damping, K =
# controller.gain; the speed limit raised above any command, so no limit acts.
KINEMATIC = ("configs/default.yaml", {"sim.duration": 2, "controller.speed_limit": 100})
DYNAMIC = ("configs/arm6_dynamic.yaml", {"sim.duration": 2, "controller.speed_limit": 100})
LAMBDA, K = 0.02, 4.0


def dls(s, lam=LAMBDA, k=K):
    """zeta = J^T (J J^T + lambda^2 I)^-1 (v_d + K e)."""
    J = s.jacobian
    x = s.target_velocity + k * s.error
    return J.T @ np.linalg.solve(J @ J.T + lam * lam * np.eye(J.shape[0]), x)


def stepped(config, sets, law):
    sim = vmsim.Simulation(config, set=sets)
    while not sim.done:
        sim.step(law(sim.state()))
    return sim.result()


def as_lists(log):
    return {c: list(log[c]) for c in log.columns}


@pytest.mark.parametrize("config, sets", [KINEMATIC, DYNAMIC], ids=["kinematic", "dynamic"])
def test_a_numpy_dls_law_reproduces_the_built_in_run(config, sets):
    builtin = vmsim.run(config, set=sets)
    assert builtin.status == "ok"
    assert np.all(builtin.log["limit_scale"] == 1.0)  # the built-in command was the dls law alone
    mine = stepped(config, sets, dls)
    assert mine.status == "ok"
    assert mine.log.columns == builtin.log.columns
    assert len(mine.log) == len(builtin.log) == 201
    bad = disagreements(as_lists(builtin.log), as_lists(mine.log), builtin.log.columns)
    assert not bad, bad[:5]
    for key in ("rms_position_error_m", "final_position_error_m", "peak_speed", "physics_steps"):
        assert abs(mine.summary[key] - builtin.summary[key]) <= 1e-9 * max(1.0, abs(builtin.summary[key])), key


def test_the_comparison_sees_a_slightly_different_law():
    config, sets = KINEMATIC
    builtin = vmsim.run(config, set=sets)
    other = stepped(config, sets, lambda s: dls(s, k=K * 1.001))
    assert disagreements(as_lists(builtin.log), as_lists(other.log), ["pos_err"])


def test_stepping_the_built_in_command_is_the_run():
    config, sets = DYNAMIC
    builtin = vmsim.run(config, set=sets)
    sim = vmsim.Simulation(config, set=sets)
    while not sim.done:
        sim.step()
    r = sim.result()
    for c in builtin.log.columns:
        np.testing.assert_array_equal(r.log[c], builtin.log[c], err_msg=c)


def test_the_state_agrees_with_the_motion_it_predicts():
    # Kinematic mode integrates zeta exactly over the period: the ee moves by about J zeta dt.
    sim = vmsim.Simulation("configs/default.yaml", set={"sim.duration": 0.5})
    dt = sim.control_period
    assert dt == pytest.approx(0.01)
    s0 = sim.state()
    assert s0.k == 0 and s0.t == 0.0
    assert s0.jacobian.shape == (6, 6)  # pose task: 6 rows over the 6 joints
    assert s0.error.shape == s0.target_velocity.shape == (6,)
    np.testing.assert_allclose(s0.error[:3], s0.target_position - s0.ee_position, atol=1e-12)
    np.testing.assert_array_equal(s0.q, [0, -0.3, -2.0, 0, -0.8, 0])
    np.testing.assert_array_equal(s0.zeta, np.zeros(6))
    assert s0.vehicle_position is None  # a fixed base
    zeta = 0.01 * np.arange(1, 7)
    sim.step(zeta)
    s1 = sim.state()
    assert s1.k == 1 and s1.t == pytest.approx(dt)
    np.testing.assert_array_equal(s1.zeta, zeta)
    np.testing.assert_allclose(s1.q, s0.q + zeta * dt, atol=1e-15)
    np.testing.assert_allclose((s1.ee_position - s0.ee_position) / dt, s0.jacobian[:3] @ zeta, atol=1e-3)
    # the circle's analytic velocity: |v| = 2 pi r / period
    assert np.linalg.norm(s0.target_velocity[:3]) == pytest.approx(2 * np.pi * 0.12 / 5)


def test_a_moving_vehicle_reports_its_pose():
    sim = vmsim.Simulation("configs/uvms_kinematic.yaml", set={"sim.duration": 0.1})
    s = sim.state()
    assert s.vehicle_position.shape == (3,)
    assert s.vehicle_rotation.shape == (3, 3)
    np.testing.assert_allclose(s.vehicle_rotation @ s.vehicle_rotation.T, np.eye(3), atol=1e-12)
    assert s.jacobian.shape[1] == sim.nzeta == len(sim.dof_names)
    nu = np.zeros(sim.nzeta)
    nu[0] = 0.5  # surge [m/s]
    sim.step(nu)
    moved = sim.state().vehicle_position - s.vehicle_position
    assert np.linalg.norm(moved) == pytest.approx(0.5 * sim.control_period, rel=1e-6)


def test_an_early_result_is_a_cancelled_run(tmp_path):
    sim = vmsim.Simulation("configs/planar_dls_inside.yaml", out=tmp_path)
    for _ in range(10):
        sim.step(np.zeros(2))
    r = sim.result()
    assert r.status == "cancelled"
    assert len(r.log) == 10
    assert (tmp_path / "summary.json").exists() and (tmp_path / "log.csv").exists()
    assert sim.done
    with pytest.raises(RuntimeError):
        sim.step(np.zeros(2))
    with pytest.raises(RuntimeError):
        sim.result()


def test_bad_commands_raise_and_the_run_goes_on():
    sim = vmsim.Simulation("configs/planar_dls_inside.yaml", set={"sim.duration": 0.05})
    with pytest.raises(ValueError):
        sim.step(np.zeros(3))
    with pytest.raises(ValueError):
        sim.step(np.zeros((2, 1)))
    with pytest.raises(TypeError):
        sim.step("fast")
    with pytest.raises(vmsim.ConfigError):
        vmsim.Simulation({"controller": {"method": "magic"}})
    sim.step([0.1, 0.2])  # a list converts
    while not sim.done:
        sim.step()
    with pytest.raises(RuntimeError):
        sim.state()
    assert sim.result().status == "ok"


def test_a_non_finite_command_diverges():
    sim = vmsim.Simulation("configs/planar_dls_inside.yaml")
    sim.step(np.array([np.nan, 0.0]))
    assert sim.done  # the tick that logged the command stopped the run
    r = sim.result()
    assert r.status == "diverged"
    assert "non-finite" in r.reason
    assert len(r.log) == 1


def test_the_live_view_follows_the_simulation_without_copies():
    sim = vmsim.Simulation("configs/uvms_kinematic.yaml", set={"sim.duration": 0.1})
    live = sim.live
    arrays = {f: getattr(live, f) for f in FIELDS}
    rng = np.random.default_rng(5)
    while not sim.done:
        copy = sim.state()
        assert live.k == copy.k and live.t == copy.t
        for f in FIELDS:
            np.testing.assert_array_equal(getattr(live, f), getattr(copy, f), err_msg=f)
            assert getattr(live, f) is arrays[f]  # the same array object, updated in place
        sim.step(0.01 * rng.standard_normal(sim.nzeta))
    with pytest.raises(ValueError):
        live.q[0] = 1.0  # read-only
    assert live.k == copy.k == 10  # the last tick, where the run ended
    sim.result()
    del sim
    assert live.q.shape == (copy.q.size,)  # the arrays keep the simulation alive


FIELDS = ["q", "zeta", "builtin_zeta", "jacobian", "error", "target_velocity", "ee_position", "ee_rotation",
          "target_position", "target_rotation", "vehicle_position", "vehicle_rotation"]
