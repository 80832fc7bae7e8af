"""The tree, solve and simulate against the CLI's outputs and the engine's invariants."""
import json

import numpy as np
import pytest

import gdch
from conftest import scenario_path


@pytest.fixture(scope="module")
def lt():
    return gdch.tree(gdch.load(scenario_path("lt")))


def test_tree_sizes_equal_the_cli(cli, lt):
    code, out, _ = cli("tree", scenario_path("lt"), "--json")
    assert code == 0
    summary = json.loads(out)
    assert lt.levels == summary["levels"] == len(lt.sizes)
    assert [lt.node_count(k) for k in range(lt.levels)] == summary["joint_nodes_per_level"]
    assert [s["joint_actions"] for s in lt.sizes] == summary["joint_actions_per_level"]
    assert lt.vehicle_count == 2 and lt.memory_bytes > 0 and lt.build_seconds > 0


def test_solve_equals_the_cli_json(cli, lt):
    for model in ["l1", "qlk", "robust", "sspe"]:
        code, out, _ = cli("solve", scenario_path("lt"), "--model", model, "--types", "0.5,-0.5", "--json", "-")
        assert code == 0
        run = json.loads(out)["runs"][0]
        r = gdch.solve(lt, model, [0.5, -0.5])
        assert len(r) == len(run["nodes"]) and r.truncated == run["truncated"]
        for node, expected in zip(r.nodes, run["nodes"]):
            assert (node.level, node.node) == (expected["level"], expected["node"])
            for sol, v in zip(node.solutions, expected["vehicles"]):
                assert sol.trajectories == [x["trajectory"] for x in v["solution"]]
                assert sol.probabilities == pytest.approx([x["probability"] for x in v["solution"]])
                assert sol.mixed == v["mixed"]
                assert len(sol.names) == len(sol.trajectories)
                beliefs = node.beliefs[sol.vehicle]
                assert len(beliefs) == len(v.get("beliefs", []))
                for b, eb in zip(beliefs, v.get("beliefs", [])):
                    assert b.about == [x.id for x in lt.scenario.vehicles].index(eb["about"])
                    assert b.consistent.dtype == np.bool_
                    assert b.consistent.shape == (len(b.models), len(b.type_grid))
                    for m, name in enumerate(b.models):
                        types = [g for g, on in zip(b.type_grid, b.consistent[m]) if on]
                        assert types == eb["consistent_types"][name]
    assert gdch.solve(lt, "l1").find(0, 0).level == 0
    assert gdch.solve(lt, "l1").find(1, 10**9) is None


def test_solving_again_gives_the_same_result(lt):
    # the tree's session keeps what it solved; a second call (after others) is unchanged
    first = gdch.solve(lt, "robust", [0.0, 1.0])
    for m in gdch.models():
        gdch.solve(lt, m, [1.0, -1.0])
    again = gdch.solve(lt, "robust", [0.0, 1.0])
    assert [[s.trajectories for s in n.solutions] for n in first.nodes] == [
        [s.trajectories for s in n.solutions] for n in again.nodes]


def test_simulate_motion_and_table_equal_the_cli(cli, lt, tmp_path):
    out = tmp_path / "traj.csv"
    code, _, _ = cli("simulate", scenario_path("lt"), "--model", "sspe", "--trajectories", out, "--all-outcomes")
    assert code == 0
    sim = gdch.simulate(lt, "sspe")
    assert sim.trajectories_csv(all_outcomes=True) == out.read_text()
    assert sim.mode == ("sampled" if sim.fell_back else "enumerated")
    assert gdch.simulate(lt, "ac").mode == "enumerated"
    assert sum(o.weight for o in sim.outcomes) == pytest.approx(1.0)
    assert 0.0 <= sim.crash_probability <= 1.0
    o = sim.outcomes[sim.most_probable]
    m = o.motion(0)
    assert m.dtype == np.float64 and m.shape == (1 + lt.levels * 20, 5)  # t = 0, then 20 samples a step
    assert m[0, 0] == 0.0 and m[-1, 0] == pytest.approx(6.0)
    assert np.all(np.diff(m[:, 0]) > 0)
    assert set(o.trajectories) == {1, 2} and set(o.maneuvers) == {1, 2}
    assert all(len(x) == lt.levels and set(x) <= {"W", "P"} for x in o.maneuvers.values())
    rows = [r.split(",") for r in sim.trajectories_csv().splitlines()[1:]]
    first_vehicle = [list(map(float, r[4:])) for r in rows if r[3] == "1"]
    assert np.allclose(np.array(first_vehicle), m)
    sampled = gdch.simulate(lt, "sspe", mode="sample", samples=50, seed=3)
    assert sampled.mode == "sampled" and len(sampled.outcomes) == 50


def test_wrong_arguments_raise_value_error(lt):
    with pytest.raises(ValueError, match='model: unknown model "nosuch"'):
        gdch.solve(lt, "nosuch")
    with pytest.raises(ValueError, match="types: expected 2 types"):
        gdch.solve(lt, "l1", [0.5])
    with pytest.raises(ValueError, match="types: expected types in"):
        gdch.solve(lt, "l1", [0.5, 2.0])
    with pytest.raises(ValueError, match="mode"):
        gdch.simulate(lt, "l1", mode="all")
    with pytest.raises(ValueError, match="qlk"):
        gdch.solve(lt, "qlk:lambda=-3")
    assert len(gdch.solve(lt, "qlk:lambda=0.5")) > 0


def test_a_tree_over_its_budget_raises_resource_error():
    s = gdch.load(scenario_path("ic"))
    s.game.memory_budget_mib = 1
    with pytest.raises(gdch.ResourceError):
        gdch.tree(s)
    assert issubclass(gdch.ResourceError, RuntimeError)
