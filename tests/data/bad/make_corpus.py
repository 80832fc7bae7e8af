#!/usr/bin/env python3
"""Regenerates the bad-input corpus from ../good/crossing.json.

Each case is (name, edit, expected). `edit` is either a function that changes the parsed
base scenario, or a string that replaces the whole file. `expected` is the message gdch must
print after "FILE: ", written by hand from the scenario-format documentation. Writes NAME.json
and expected.tsv (name TAB expected). Run it after changing the cases; commit its output.
"""
import copy, json, os

here = os.path.dirname(os.path.abspath(__file__))
base_text = open(os.path.join(here, "..", "good", "crossing.json")).read()
base = json.loads(base_text)

def setp(pointer, value):
    def edit(d):
        parts = pointer.strip("/").split("/")
        node = d
        for p in parts[:-1]:
            node = node[int(p)] if isinstance(node, list) else node[p]
        last = parts[-1]
        if isinstance(node, list): node[int(last)] = value
        else: node[last] = value
    return edit

def delp(pointer):
    def edit(d):
        parts = pointer.strip("/").split("/")
        node = d
        for p in parts[:-1]:
            node = node[int(p)] if isinstance(node, list) else node[p]
        last = parts[-1]
        if isinstance(node, list): del node[int(last)]
        else: del node[last]
    return edit

def both(*edits):
    def edit(d):
        for e in edits: e(d)
    return edit

V1 = "/vehicles/1"
cases = [
  # malformed text
  ("syntax-trailing-comma", '{"schema_version": 1,}\n', "line 1, column 22: malformed JSON: syntax error while parsing object key - unexpected '}'; expected string literal"),
  ("syntax-empty-file", "", "line 1, column 1: malformed JSON: syntax error while parsing value - unexpected end of input; expected '[', '{', or a literal"),
  ("syntax-unclosed", '{"schema_version": 1,\n "road": {\n', "line 3, column 1: malformed JSON: syntax error while parsing object key - unexpected end of input; expected string literal"),
  ("syntax-bare-word", '{"schema_version": one}\n', "line 1, column 20: malformed JSON: syntax error while parsing value - invalid literal; last read: '\"schema_version\": o'"),
  ("syntax-number-overflow", '{"schema_version": 1,\n "name": 2e999}\n', "line 2, column 10: malformed JSON: number out of range: 2e999"),
  ("root-array", "[1, 2]\n", "/: expected an object, got an array"),
  ("syntax-nul-byte", '{"schema_version": 1}\n\0{"ignored": true}\n', "line 2, column 1: malformed JSON: a NUL byte (not a text file?)"),
  # repeated keys: the parser keeps the last, so they are refused with both places
  ("duplicate-key-root", base_text.replace('  "name": "crossing",\n', '  "name": "crossing",\n  "name": "crossing again",\n'), "line 4, column 3: key \"name\" appears twice in the root object (first at line 3, column 3)"),
  ("duplicate-key-vehicle", base_text.replace('"speed_mps": 9, "model": "ac"', '"speed_mps": 9, "model": "ac", "speed_mps": 12'), "line 19, column 92: key \"speed_mps\" appears twice in /vehicles/1 (first at line 19, column 61)"),
  ("duplicate-key-game", base_text.replace('"game": {"dt_p_s": 2,', '"game": {"dt_p_s": 2, "dt_p_s": 3,'), "line 21, column 25: key \"dt_p_s\" appears twice in /game (first at line 21, column 12)"),
  # root
  ("missing-schema-version", delp("/schema_version"), "/: missing required key \"schema_version\""),
  ("future-schema-version", setp("/schema_version", 2), "/schema_version: unsupported schema version 2 (this gdch reads version 1)"),
  ("unknown-root-key", setp("/colour", "red"), "/colour: unknown key (known keys here: description, game, name, observed, road, schema_version, success, sweep, vehicles)"),
  ("missing-road", delp("/road"), "/: missing required key \"road\""),
  ("vehicles-empty", setp("/vehicles", []), "/vehicles: expected at least one vehicle, got an empty array"),
  ("vehicles-not-array", setp("/vehicles", {"id": 1}), "/vehicles: expected an array, got an object"),
  # vehicles
  ("gamma-string", setp(V1 + "/gamma", "high"), "/vehicles/1/gamma: expected a number in [-1, 1], got \"high\""),
  ("gamma-out-of-range", setp(V1 + "/gamma", 1.5), "/vehicles/1/gamma: expected a number in [-1, 1], got 1.5"),
  ("speed-negative", setp(V1 + "/speed_mps", -3), "/vehicles/1/speed_mps: expected a number in [0, 60], got -3"),
  ("length-zero", setp(V1 + "/length_m", 0), "/vehicles/1/length_m: expected a number in (0, 30], got 0"),
  ("width-negative", setp(V1 + "/width_m", -1.8), "/vehicles/1/width_m: expected a number in (0, 10], got -1.8"),
  ("s0-negative", setp(V1 + "/s0_m", -5), "/vehicles/1/s0_m: expected a number >= 0, got -5"),
  ("s0-beyond-path", setp(V1 + "/s0_m", 500), "/vehicles/1/s0_m: expected a position on the path, in [0, 120.00] m, got 500"),
  ("id-not-integer", setp(V1 + "/id", 2.5), "/vehicles/1/id: expected an integer in [0, 1000000], got 2.5"),
  ("id-missing", delp(V1 + "/id"), "/vehicles/1: missing required key \"id\""),
  ("id-duplicate", setp(V1 + "/id", 1), "/vehicles/1/id: duplicate vehicle id \"1\" (also at /vehicles/0)"),
  ("unknown-model", setp(V1 + "/model", "level7"), "/vehicles/1/model: expected one of maxmax, maxmin, ac, nac, impatient, l1, qlk, spne, sspe, mspe, robust, got \"level7\""),
  ("unknown-path", setp(V1 + "/path", "westbound"), "/vehicles/1/path: unknown path \"westbound\" (known paths: northbound, eastbound)"),
  ("path-not-string", setp(V1 + "/path", 3), "/vehicles/1/path: expected a non-empty string, got 3"),
  ("unknown-vehicle-key", setp(V1 + "/colour", "red"), "/vehicles/1/colour: unknown key (known keys here: accel_mps2, gamma, id, length_m, model, name, options, path, s0_m, speed_mps, width_m)"),
  ("option-array", setp(V1 + "/options", {"levels": [1, 2]}), "/vehicles/1/options/levels: expected a number, true/false or a string, got an array"),
  ("accel-over-limit", setp(V1 + "/accel_mps2", 7), "/vehicles/1/accel_mps2: expected |accel| at most max_accel_mps2 (5), got 7"),
  ("speed-over-limit", setp(V1 + "/speed_mps", 30), "/vehicles/1/speed_mps: expected at most the speed limit max_speed_mps (22), got 30"),
  ("vehicles-overlap", both(setp("/vehicles/0/s0_m", 60), setp(V1 + "/s0_m", 60)), "/vehicles/1/s0_m: vehicle 2 overlaps vehicle 1 at the start (footprint gap 0.00 m, crash gap 0.1 m)"),
  ("no-feasible-root-trajectory", both(setp("/game/limits", {"max_lat_accel_mps2": 0.5, "normal_lat_accel_mps2": 0.5}),
                                       setp("/road/paths/1/points", [[-60, 0], [0, 0], [0, 60]]),
                                       setp(V1 + "/s0_m", 58), setp(V1 + "/speed_mps", 9)),
   "/vehicles/1: vehicle 2 has no feasible trajectory at the start: all 4 candidates violate the kinematic limits (game.limits); lower its speed or acceleration, or relax the limits"),
  ("option-unknown-for-model", setp(V1 + "/options", {"level": 2}), "/vehicles/1/options/level: model ac takes no option \"level\" (its options: step_safety)"),
  ("option-level-out-of-range", setp("/vehicles/0/options", {"level": 5}), "/vehicles/0/options/level: expected an integer in [1, 3], got 5"),
  ("option-bad-choice", setp("/vehicles/0/options", {"response": "best"}), "/vehicles/0/options/response: expected one of pairs, expected, union, got \"best\""),
  ("option-for-model-without-options", both(setp(V1 + "/model", "sspe"), setp(V1 + "/options", {"lambda": 1})), "/vehicles/1/options/lambda: model sspe takes no option \"lambda\" (it has no options)"),
  ("too-many-vehicles", setp("/vehicles", [{"id": k, "path": "eastbound", "s0_m": 10 * k} for k in range(9)]), "/vehicles: at most 8 vehicles are supported, got 9"),
  # road
  ("paths-empty", setp("/road/paths", []), "/road/paths: expected at least one path, got an empty array"),
  ("path-both-lanes-and-points", setp("/road/paths/0/points", [[0, 0], [1, 1]]), "/road/paths/0: expected exactly one of \"lanes\" (lane ids) and \"points\" (a polyline)"),
  ("path-unknown-lane", setp("/road/paths/0/lanes", ["south", "middle"]), "/road/paths/0/lanes/1: unknown lane \"middle\""),
  ("path-lanes-disconnected", setp("/road/lanes/1/centreline", [[5, 0], [5, 60]]), "/road/paths/0/lanes/1: lane \"north\" starts 5.00 m from the end of the previous lane (at most 1 m allowed)"),
  ("path-degenerate-points", setp("/road/paths/1/points", [[3, 3], [3, 3]]), "/road/paths/1/points: degenerate path: needs at least two distinct points"),
  ("path-too-short", setp("/road/paths/1/points", [[0, 0], [0.2, 0]]), "/road/paths/1/points: degenerate path: is shorter than 0.5 m"),
  ("path-far-coordinate", setp("/road/paths/1/points", [[0, 0], [5e6, 0]]), "/road/paths/1/points: degenerate path: has a coordinate beyond 1000 km from the origin"),
  ("path-too-long", setp("/road/paths/1/points", [[-9e5, 0], [9e5, 0]]), "/road/paths/1/points: degenerate path: is longer than 100 km"),
  ("type-grid-too-fine", setp("/game/type_grid", [k / 20 - 1 for k in range(41)]), "/game/type_grid: expected at most 32 types, got 41"),
  ("path-one-point", setp("/road/paths/1/points", [[0, 0]]), "/road/paths/1/points: expected at least 2 points, got 1"),
  ("point-not-pair", setp("/road/paths/1/points", [[0, 0], [1, 2, 3]]), "/road/paths/1/points/1: expected a point [x, y], got an array"),
  ("point-coordinate-string", setp("/road/paths/1/points", [[0, 0], ["10", 0]]), "/road/paths/1/points/1/0: expected a number, got \"10\""),
  ("path-kind-unknown", setp("/road/paths/1/kind", "u_turn"), "/road/paths/1/kind: expected one of through, left_turn, right_turn, merge, exit, got \"u_turn\""),
  ("path-speed-range-reversed", setp("/road/paths/1/proceed_speed_mps", [10, 5]), "/road/paths/1/proceed_speed_mps: expected min <= max, got [10, 5]"),
  ("path-duplicate-id", setp("/road/paths/1/id", "northbound"), "/road/paths/1/id: duplicate path id \"northbound\" (also at /road/paths/0)"),
  ("lane-duplicate-id", setp("/road/lanes/1/id", "south"), "/road/lanes/1/id: duplicate lane id \"south\" (also at /road/lanes/0)"),
  ("lane-degenerate", setp("/road/lanes/0/centreline", [[0, -60], [0, -60]]), "/road/lanes/0/centreline: degenerate centreline: needs at least two distinct points"),
  ("lane-width-zero", setp("/road/lanes/0/width_m", 0), "/road/lanes/0/width_m: expected a number in [0.5, 20], got 0"),
  ("lane-missing-centreline", delp("/road/lanes/0/centreline"), "/road/lanes/0: missing required key \"centreline\""),
  ("stop-line-three-points", setp("/road/stop_lines/0/points", [[0, 0], [1, 0], [2, 0]]), "/road/stop_lines/0/points: expected exactly 2 points, got 3"),
  ("box-two-points", setp("/road/intersection_boxes/0/polygon", [[0, 0], [1, 0]]), "/road/intersection_boxes/0/polygon: expected at least 3 points, got 2"),
  # game
  ("dt-not-dividing", setp("/game/dt_p_s", 2.5), "/game/dt_p_s: the decision period 2.5 s does not divide the horizon dt_h_s 6 s"),
  ("dt-zero", setp("/game/dt_p_s", 0), "/game/dt_p_s: expected a number in (0, 60], got 0"),
  ("sample-not-dividing", setp("/game/sample_dt_s", 0.3), "/game/sample_dt_s: the sample step 0.3 s does not divide the decision period dt_p_s 2 s"),
  ("discount-zero", setp("/game/discount", 0), "/game/discount: expected a number in (0, 1], got 0"),
  ("type-grid-unsorted", setp("/game/type_grid", [0, -1, 1]), "/game/type_grid/1: expected types in increasing order, got -1 after 0"),
  ("type-grid-out-of-range", setp("/game/type_grid", [-1, 2]), "/game/type_grid/1: expected a number in [-1, 1], got 2"),
  ("type-grid-empty", setp("/game/type_grid", []), "/game/type_grid: expected at least one type, got an empty array"),
  ("trajectories-negative", setp("/game/trajectories", {"wait": -1}), "/game/trajectories/wait: expected an integer in [0, 64], got -1"),
  ("trajectories-none", setp("/game/trajectories", {"wait": 0, "proceed": 0}), "/game/trajectories: expected at least one trajectory per node, got wait 0 and proceed 0"),
  ("safety-preset-unknown", setp("/game/safety", {"preset": "sigmoid"}), "/game/safety/preset: expected one of logistic, authors_erf, got \"sigmoid\""),
  ("aggregation-unknown", setp("/game/aggregation", "sum"), "/game/aggregation: expected one of lexicographic, threshold_scalar, got \"sum\""),
  ("limits-normal-above-max", setp("/game/limits", {"normal_accel_mps2": 6}), "/game/limits/normal_accel_mps2: expected at most max_accel_mps2 (5), got 6"),
  ("game-unknown-key", setp("/game/horizon", 6), "/game/horizon: unknown key (known keys here: aggregation, crash_gap_m, discount, dt_h_s, dt_p_s, limits, memory_budget_mib, merge_tolerance_m, progress, safety, sample_dt_s, stop_window_m, trajectories, type_grid, value)"),
  ("too-many-levels", both(setp("/game/dt_p_s", 0.5), setp("/game/dt_h_s", 10)), "/game/dt_p_s: the game has 20 decision levels; at most 12 are supported"),
  # success, sweep, observed
  ("success-unknown-kind", setp("/success", {"kind": "arrive"}), "/success/kind: expected one of none, intersection_clearance, merge_before_intersection, parking_pullout, got \"arrive\""),
  ("success-missing-box", setp("/success", {"kind": "intersection_clearance", "turning_vehicle": 1}), "/success: missing required key \"box\""),
  ("success-unknown-vehicle", setp("/success", {"kind": "intersection_clearance", "turning_vehicle": 9, "box": "box"}), "/success/turning_vehicle: no vehicle with id 9"),
  ("success-unknown-box", setp("/success", {"kind": "intersection_clearance", "turning_vehicle": 1, "box": "square"}), "/success/box: no intersection box with id \"square\""),
  ("success-same-vehicles", setp("/success", {"kind": "parking_pullout", "parked_vehicle": 1, "approaching_vehicle": 1}), "/success/approaching_vehicle: expected a vehicle other than the parked vehicle"),
  ("sweep-unknown-field", setp("/sweep", [{"field": "/vehicles/0/colour", "values": [1]}]), "/sweep/0/values: vehicle field \"colour\" is not a settable number (settable: s0_m, speed_mps, accel_mps2, length_m, width_m, gamma)"),
  ("sweep-out-of-range", setp("/sweep", [{"field": "/vehicles/0/gamma", "range": [0, 2, 3]}]), "/sweep/0/range: 2 is out of range for /vehicles/0/gamma: expected [-1, 1]"),
  ("sweep-bad-range", setp("/sweep", [{"field": "/vehicles/0/speed_mps", "range": [5, 10]}]), "/sweep/0/range: expected [lo, hi, n], got an array"),
  ("sweep-vehicle-index", setp("/sweep", [{"field": "/vehicles/5/speed_mps", "values": [3]}]), "/sweep/0/values: no vehicle at index 5 (the scenario has 2)"),
  ("observed-bad-maneuver", setp("/observed", {"maneuvers": [{"vehicle": 1, "levels": ["wait", "go"]}]}), "/observed/maneuvers/0/levels/1: expected \"wait\" or \"proceed\", got \"go\""),
  ("observed-unknown-vehicle", setp("/observed", {"tracks": [{"vehicle": 7, "samples": [[0, 0, 0, 0, 0]]}]}), "/observed/tracks/0/vehicle: no vehicle with id 7"),
  ("observed-time-backwards", setp("/observed", {"tracks": [{"vehicle": 1, "samples": [[0, 0, 0, 0, 1], [0, 1, 0, 0, 1]]}]}), "/observed/tracks/0/samples/1/0: expected increasing sample times, got 0"),
]

lines = []
for name, edit, expected in cases:
    path = os.path.join(here, name + ".json")
    if isinstance(edit, str):
        text = edit
    else:
        d = copy.deepcopy(base)
        edit(d)
        text = json.dumps(d, indent=2) + "\n"
    open(path, "w").write(text)
    lines.append(name + "\t" + expected)
open(os.path.join(here, "expected.tsv"), "w").write("\n".join(lines) + "\n")
print(len(cases), "cases")
