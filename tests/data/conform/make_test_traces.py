#!/usr/bin/env python3
"""Writes the small traces of tests/data/conform (run from the repository root).

* tiny_roll.jsonl: a hand-made 5-round trace (ball roll, one dash, turn + turn_neck,
  recover + say) whose states follow from the model by hand (see the comments below).
* malformed_*.jsonl: copies of tiny_roll with one defect each.
* dash_cut.jsonl: the setup and first segment of tests/data/rcss/dash.jsonl, unchanged.
* dash_cut_corrupted.jsonl: the same with l1.vx of round 5 moved by 1e-6.
"""
import copy
import json
import math

OUT = "tests/data/conform/"


def player(x, vx, body=0.0, neck=0.0, stamina=8000.0, capacity=130600.0, counts=None):
    return {"type": 0, "state": 1, "x": x, "y": 0.0, "vx": vx, "vy": 0.0, "body": body, "neck": neck,
            "stamina": stamina, "effort": 1.0, "recovery": 1.0, "capacity": capacity,
            "view": ["h", 119.99999999999999], "focus_point": [0.0, 0.0], "counts": counts or [0] * 12}


def tiny():
    header = {
        "type": "header", "scenario": "tiny_roll", "description": "hand-made conform test trace",
        "notes": [], "server_version": "19.0.0", "simulator_random_seed": 1, "referee_enabled": False,
        "recorded": {"see": False, "sense_body": False, "cycle_row_objects": ["ball", "players"]},
        "noise": "off",
        "players": [{"id": "l1", "team": "Left", "side": "l", "unum": 1, "goalie": False, "version": 19}],
        "segments": {"setup": {}, "run": {}}, "n_rounds": 5,
        "server_param": {"ball_decay": 0.94, "player_rand": 0, "ball_rand": 0, "kick_rand": 0, "wind_none": 1,
                         "coach": 1, "coach_w_referee": 0, "not_a_param": 5},
        "player_param": {"allow_mult_default_type": 1},
        "player_type_0": {"id": 0, "player_decay": 0.4, "kick_rand": 0},
        "counts_order": ["kick", "dash", "turn", "catch", "move", "turn_neck", "change_view", "say", "tackle",
                         "pointto", "attentionto", "change_focus"],
    }
    # Ball: set to (0,0) with v = (1,0); each step p += v, v *= 0.94.
    bx, bv, balls = 0.0, 1.0, []
    for _ in range(4):
        bx += bv
        bv *= 0.94
        balls.append({"x": bx, "y": 0.0, "vx": bv, "vy": 0.0})
    # Player at (-10,0): dash 100 -> a = 0.6, p += 0.6, v = 0.24; then it coasts (decay 0.4).
    # Stamina: -100 + 45 after the dash; +45 the next step (capacity loses what is recovered);
    # (recover) restores 8000 / 130600 and nothing is recovered on top.
    turned = math.degrees(math.radians(90.0) / (1.0 + 5.0 * 0.24))
    p1 = player(-10.0, 0.0)
    p2 = player(-10.0 + 0.6, 0.6 * 0.4, stamina=7945.0, capacity=130555.0, counts=[0, 1] + [0] * 10)
    p3 = player(-9.4 + 0.24, 0.24 * 0.4, body=turned, neck=-30.0, stamina=7990.0, capacity=130510.0,
                counts=[0, 1, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0])
    p4 = player(-9.16 + 0.096, 0.096 * 0.4, body=turned, neck=-30.0,
                counts=[0, 1, 1, 0, 0, 1, 0, 1, 0, 0, 0, 0])
    commands = [
        {"trainer": ["(change_mode play_on)", "(move (ball) 0 0 0 1 0)", "(move (player Left 1) -10 0 0 0 0)"]},
        {"l1": ["(dash 100)"]},
        {"l1": ["(turn 90)(turn_neck -30)"]},
        {"trainer": ["(recover)"], "l1": ["(say \"hi\")"]},
        {},
    ]
    segs = ["setup", "run", "run", "run", None]
    # received: sense_body is not recorded; l1 hears the trainer's play_on (as the referee's) and
    # its own say, each after the step that follows the command.
    received = [{"l1": []}, {"l1": ["(hear 0 referee play_on)"]}, {"l1": []}, {"l1": []},
                {"l1": ["(hear 4 self \"hi\")"]}]
    rows = [{"type": "cycle", "round": 0, "time": 0, "seg": "setup", "playmode": None, "ball": None,
             "players": None, "commands": commands[0], "server_log_key": [0, 0], "received": received[0]}]
    for r, pl in enumerate([p1, p2, p3, p4], start=1):
        row = {"type": "cycle", "round": r, "time": r, "seg": segs[r], "playmode": "play_on",
               "score": [0, 0], "ball": balls[r - 1], "players": {"l1": pl}, "commands": commands[r],
               "received": received[r]}
        if segs[r] is not None:
            row["server_log_key"] = [r, 0]
        rows.append(row)
    final = lambda r: {k: rows[r][k] for k in ("time", "playmode", "ball", "players")}
    segments = [
        {"type": "segment", "seg": "setup", "params": {}, "first_round": 0, "last_round": 0, "result_round": 1,
         "final": final(1)},
        {"type": "segment", "seg": "run", "params": {}, "first_round": 1, "last_round": 3, "result_round": 4,
         "final": final(4)},
    ]
    footer = {"type": "footer", "issues": []}
    return [header] + rows + segments + [footer]


def write(name, lines):
    with open(OUT + name, "w") as f:
        for item in lines:
            f.write(item if isinstance(item, str) else json.dumps(item))
            f.write("\n")


def main():
    good = tiny()
    write("tiny_roll.jsonl", good)

    bad = copy.deepcopy(good)
    bad[3]["commands"]["l1"] = ["(dash x)"]  # line 4: round 2
    write("malformed_command.jsonl", bad)

    bad = [json.dumps(x) for x in good]
    bad[2] = bad[2][:40]  # line 3: cut in the middle
    write("malformed_json.jsonl", bad)

    bad = copy.deepcopy(good)
    del bad[4]["players"]["l1"]["vx"]  # line 5: round 3
    write("malformed_missing_field.jsonl", bad)

    bad = copy.deepcopy(good)
    bad.pop()  # no footer: truncated
    write("malformed_truncated.jsonl", bad)

    # Damaged rows must be input errors, never PASS on fewer comparisons.
    for key, line in (("players", 4), ("ball", 4), ("received", 4), ("server_log_key", 4), ("commands", 4)):
        bad = copy.deepcopy(good)
        del bad[line - 1][key]
        write("damaged_no_" + key + ".jsonl", bad)
    bad = copy.deepcopy(good)
    bad[3]["ball"]["x"] = "1e400"
    lines = [json.dumps(x) for x in bad]
    lines[3] = lines[3].replace('"1e400"', "1e400")  # a number beyond double
    write("damaged_huge_number.jsonl", lines)

    src = [json.loads(l) for l in open("tests/data/rcss/dash.jsonl")]
    header = src[0]
    cycles = [x for x in src if x["type"] == "cycle"]
    segments = [x for x in src if x["type"] == "segment"][:2]  # setup, dash_p100_d0
    last = segments[-1]["result_round"]
    cut_cycles = copy.deepcopy(cycles[: last + 1])
    cut_cycles[-1]["seg"] = None
    cut_cycles[-1]["commands"] = {}
    header = copy.deepcopy(header)
    header["n_rounds"] = last + 1
    header["script"] = [s for s in header["script"] if s["round"] < last]
    header["segments"] = {s["seg"]: s["params"] for s in segments}
    footer = {"type": "footer", "issues": []}
    write("dash_cut.jsonl", [header] + cut_cycles + segments + [footer])
    corrupted = copy.deepcopy(cut_cycles)
    corrupted[5]["players"]["l1"]["vx"] += 1e-6
    write("dash_cut_corrupted.jsonl", [header] + corrupted + segments + [footer])


if __name__ == "__main__":
    main()
