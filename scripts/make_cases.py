#!/usr/bin/env python3
"""Writes the claim files in cases/ that transcribe published tables and the
solver's own answers. The paper's numbers are copied as printed (seed paper,
Tables 1 and 2); "expect" records the verdict dragon-verify proved when the
file was added (decided by running it, never by wishing)."""
import json, os, subprocess, sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASES = os.path.join(ROOT, "cases")
TIMES = [0, 60, 120, 180, 240, 300]
# Table 1 of the seed paper: (handle index, axis) -> six values. The paper's
# table stops at the tail (rear) x row; its y row is missing.
T1 = {
    (0, "x"): [8.800000, 5.799165, -4.088683, -2.924664, 2.631660, 4.419575],
    (0, "y"): [0.000000, -5.771135, -6.301955, 6.112949, -5.339255, 2.321818],
    (1, "x"): [8.366286, 7.452784, -1.460651, -5.200249, 4.835382, 2.480084],
    (1, "y"): [2.819001, -3.448764, -7.402721, 4.402417, -3.543280, 4.390431],
    (51, "x"): [-9.512018, -8.671372, -5.494043, 2.996475, 5.952480, -6.289513],
    (51, "y"): [1.385148, 2.588941, 6.419419, 7.204716, -3.869304, 0.587078],
    (101, "x"): [2.841064, 5.616358, 5.276274, 1.741172, -4.998817, -6.133162],
    (101, "y"): [-9.938777, -8.050273, -7.616497, -8.503753, -6.314817, 4.092999],
    (151, "x"): [10.877538, 6.770928, 2.521627, 1.202159, 3.103582, 7.162351],
    (151, "y"): [1.727014, 8.059672, 9.692577, 9.399804, 8.348097, 4.186814],
    (201, "x"): [4.671434, -6.503727, -10.603486, -9.379430, -7.571611, -7.614541],
    (201, "y"): [10.673920, 9.108100, 1.524393, -4.035083, -6.037306, -5.030362],
    (223, "x"): [-5.427245, 7.245898, 10.985131, 7.553761, 3.426761, 2.074396],
}
# Table 2 of the seed paper: speeds (m/s).
T2 = {
    0: [1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000],
    1: [0.999454, 0.999350, 1.000237, 0.998174, 0.998063, 0.998329],
    51: [0.999385, 0.999260, 1.000115, 0.997997, 0.997785, 0.997833],
    101: [0.999334, 0.999197, 1.000033, 0.997888, 0.997632, 0.997601],
    151: [0.999296, 0.999150, 0.999975, 0.997814, 0.997535, 0.997467],
    201: [0.999265, 0.999114, 0.999932, 0.997760, 0.997467, 0.997380],
    223: [0.999254, 0.999101, 0.999916, 0.997741, 0.997444, 0.997350],
}


def num(v):
    return json.loads("%.6f" % v)  # the printed 6 decimals


def write(name, obj):
    path = os.path.join(CASES, name + ".json")
    with open(path + ".tmp", "w") as f:
        f.write(json.dumps(obj, indent=2, ensure_ascii=False) + "\n")
    os.replace(path + ".tmp", path)


def traced_handles(dragon, args):
    """Every handle of a one-instant `dragon trace`, rounded to 6 decimals."""
    out = subprocess.run([dragon, "trace"] + args, check=True, capture_output=True, text=True).stdout.splitlines()[1:]
    hs = []
    for line in out:
        _, k, _, x, y, v = line.split(",")
        hs.append({"index": int(k), "x": float("%.6f" % float(x)), "y": float("%.6f" % float(y)),
                   "speed": float("%.6f" % float(v))})
    return hs


def main():
    for j, t in enumerate(TIMES):
        handles = {}
        for (k, ax), vals in T1.items():
            handles.setdefault(k, {"index": k})[ax] = vals[j]
        write("paper-table1-t%d" % t, {
            "id": "paper-table1-t%d" % t,
            "source": "seed paper, Table 1, column %d s (positions as printed to 6 decimals: tolerance half a unit of the last digit; the table prints no y for the tail (rear))" % t,
            "claim": {"kind": "state", "time": t, "tolerance": 5e-7,
                      "handles": [handles[k] for k in sorted(handles)]},
            "expect": "refuted"})
        write("paper-table2-t%d" % t, {
            "id": "paper-table2-t%d" % t,
            "source": "seed paper, Table 2, column %d s (speeds as printed to 6 decimals, tolerance 5e-7; the paper uses a 1 s forward difference)" % t,
            "claim": {"kind": "state", "time": t, "tolerance": 5e-7,
                      "handles": [{"index": k, "speed": v[j]} for k, v in sorted(T2.items())]},
            "expect": "refuted"})
    # the solver's own answers at the same instants, every handle, 6 decimals
    dragon = os.path.join(ROOT, "build", "dragon")
    for t in TIMES:
        hs = traced_handles(dragon, ["--from", str(t), "--to", str(t)])
        write("dragon-state-t%d" % t, {
            "id": "dragon-state-t%d" % t,
            "source": "dragon trace at %d s, all 224 handles rounded to 6 decimals (the contest's result1 precision)" % t,
            "claim": {"kind": "state", "time": t, "tolerance": 5e-7, "handles": hs},
            "expect": "certified"})
    # the U-turn (question 4): every handle at -100, -50, 0, 50, 100 s, as in result4
    UTIMES = [-100, -50, 0, 50, 100]
    for t in UTIMES:
        hs = traced_handles(dragon, ["--path", "uturn", "--from", str(t), "--to", str(t)])
        name = "dragon-uturn-state-t%s" % (("m%d" % -t) if t < 0 else "%d" % t)
        write(name, {
            "id": name,
            "source": "dragon trace --path uturn at %d s, all 224 handles rounded to 6 decimals (the contest's result4 precision)" % t,
            "model": {"pitch": 1.7},
            "claim": {"kind": "state", "path": "uturn", "time": t, "tolerance": 5e-7, "handles": hs},
            "expect": "certified"})
    n = 3 * len(TIMES) + len(UTIMES) + path_cases(dragon)
    sys.stdout.write("wrote %d cases\n" % n)


def collide_json(dragon, case_file):
    out = subprocess.run([dragon, "collide", "--case", case_file, "--json"], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def path_cases(dragon):
    """Claims on paths of a case's own: a loop that crosses itself, a hairpin tighter
    than half a bench, an S-bend's speed limit, a long straight line, the contest's
    U-turn written as pieces, and a troupe of mixed benches on the spiral. Instants
    come from the solver (`dragon collide --case`, `dragon maxspeed --case`) rounded
    to the claimed digits; the verdicts are dragon-verify's."""
    PI = 3.141592653589793
    loop = {"benches": 16, "path": {"pieces": [{"line": {"length": 40}}, {"arc": {"radius": 2.8, "sweep": 4.71238898038469}},
                                                {"line": {"length": 30}}], "head": 38}}
    tmp = os.path.join(CASES, ".path-tmp.json")
    def solver_on(model):
        with open(tmp, "w") as f:
            json.dump({"id": "tmp", "model": model, "claim": {"kind": "safe_until", "time": 1}}, f)
    solver_on(loop)
    hit = collide_json(dragon, tmp)
    t_star = float("%.8f" % hit["t_hi"])
    k, m = hit["pair"]
    src = "a loop of a line, three quarters of a circle of radius 2.8 m and a line that crosses the first: the head runs into body %d on the first line (dragon collide --case: [%.10f, %.10f] s)" % (m, hit["t_lo"], hit["t_hi"])
    write("path-loop-first-collision", {"id": "path-loop-first-collision", "source": src, "model": loop,
          "claim": {"kind": "first_collision", "time": t_star, "tolerance": 1e-8, "pair": [k, m]}, "expect": "certified"})
    write("path-loop-first-collision-early", {"id": "path-loop-first-collision-early", "source": src + "; the claim 1e-7 s too late",
          "model": loop, "claim": {"kind": "first_collision", "time": round(t_star + 1e-7, 8), "tolerance": 1e-8},
          "expect": "refuted"})
    write("path-loop-safe-until", {"id": "path-loop-safe-until", "source": src + "; safe a little before",
          "model": loop, "claim": {"kind": "safe_until", "time": round(t_star - 0.05, 2)}, "expect": "certified"})
    write("path-loop-collides-by", {"id": "path-loop-collides-by", "source": src + "; not safe a little after",
          "model": loop, "claim": {"kind": "safe_until", "time": round(t_star + 0.05, 2)}, "expect": "refuted"})
    hairpin = {"benches": 12, "path": {"pieces": [{"line": {"length": 30}}, {"arc": {"radius": 0.14, "sweep": PI}},
                                                  {"line": {"length": 30}}], "head": 29}}
    solver_on(hairpin)
    hp = collide_json(dragon, tmp)
    write("path-hairpin-jump", {"id": "path-hairpin-jump",
          "source": "a hairpin of radius 0.14 m, tighter than half a bench: the first point behind handle %d switches legs at %.9f s, where dragon collide sees a 'collision' and warns; dragon-verify does not certify across the jump" % (hp["jump"]["handle"] if hp["jump"] else -1, hp["t_hi"]),
          "model": hairpin, "claim": {"kind": "first_collision", "time": float("%.9f" % hp["t_hi"]), "tolerance": 1e-8},
          "expect": "undecided"})
    # a keyhole: the path turns into a loop of radius 2 m and comes back 0.25 m beside itself,
    # closer than a bench is wide: the legs collide (radii above half a spacing: no jump)
    al = 1.01
    key = {"benches": 20, "path": {"pieces": [{"line": {"length": 50}}, {"arc": {"radius": 2, "sweep": -al}},
                                              {"arc": {"radius": 2, "sweep": round(PI + 2 * al, 15)}}, {"arc": {"radius": 2, "sweep": -al}},
                                              {"line": {"length": 40}}], "head": 49}}
    solver_on(key)
    kh = collide_json(dragon, tmp)
    ksrc = "a keyhole: a line, a loop of radius 2 m and the line back 0.25 m beside the first, closer than the 0.3 m benches are wide: body %d on the way in and the head on the way out collide (dragon collide --case: [%.10f, %.10f] s)" % (kh["pair"][1], kh["t_lo"], kh["t_hi"])
    write("path-keyhole-legs-collide", {"id": "path-keyhole-legs-collide", "source": ksrc, "model": key,
          "claim": {"kind": "first_collision", "time": float("%.8f" % kh["t_hi"]), "tolerance": 1e-8}, "expect": "certified"})
    write("path-keyhole-legs-collide-late", {"id": "path-keyhole-legs-collide-late", "source": ksrc + "; the claim 1e-7 s late",
          "model": key, "claim": {"kind": "first_collision", "time": round(float("%.8f" % kh["t_hi"]) + 1e-7, 8), "tolerance": 1e-8},
          "expect": "refuted"})
    sbend = {"benches": 20, "path": {"pieces": [{"line": {"length": 50}}, {"arc": {"radius": 1.8, "sweep": 2.4}},
                                                {"arc": {"radius": 2.2, "sweep": -2.4}}, {"line": {"length": 40}}], "head": 48}}
    solver_on(sbend)
    ms = json.loads(subprocess.run([dragon, "maxspeed", "--case", tmp, "--from", "0", "--to", "30", "--step", "0.02", "--json"],
                                   check=True, capture_output=True, text=True).stdout)
    v = float("%.9f" % (0.5 * (ms["speed_lo"] + ms["speed_hi"])))
    write("path-s-bend-max-head-speed", {"id": "path-s-bend-max-head-speed",
          "source": "an S-bend (arcs of 1.8 m and 2.2 m): the largest head speed keeping every handle at or below 2 m/s for t in [0, 30] s (dragon maxspeed --case: [%.10f, %.10f] m/s)" % (ms["speed_lo"], ms["speed_hi"]),
          "model": sbend, "claim": {"kind": "max_head_speed", "speed": v, "tolerance": 1e-8, "limit": 2, "window": [0, 30]},
          "expect": "certified"})
    line = {"path": {"pieces": [{"line": {"length": 600}}], "head": 430}}
    write("path-straight-line", {"id": "path-straight-line", "source": "the contest's 223 benches on a 600 m straight line: nothing ever touches",
          "model": line, "claim": {"kind": "safe_until", "time": 150}, "expect": "certified"})
    write("path-straight-line-no-collision", {"id": "path-straight-line-no-collision",
          "source": "the same line: a first collision at 150 s is refuted (nothing touches by 151 s)",
          "model": line, "claim": {"kind": "first_collision", "time": 150, "tolerance": 1}, "expect": "refuted"})
    # the U-turn of question 4 as pieces: the spiral in from 24 turns to the entry, the two arcs, the spiral out
    uo = json.loads(subprocess.run([dragon, "uturn", "--json"], check=True, capture_output=True, text=True).stdout)
    b = 1.7 / (2 * PI)
    far = 2 * PI * 24
    S = lambda th: 0.5 * b * (th * (1 + th * th) ** 0.5 + __import__("math").asinh(th))
    e, c1, tg = uo["entry"], uo["centers"][0], uo["tangent"]
    sw1 = -uo["alpha"] if (c1[0] - e[0]) * tg[1] - (c1[1] - e[1]) * tg[0] > 0 else uo["alpha"]
    ut = {"pitch": 1.7, "path": {"pieces": [{"spiral": {"pitch": 1.7, "from": far, "to": uo["theta_entry"]}},
                                            {"arc": {"radius": uo["r1"], "sweep": sw1}}, {"arc": {"radius": uo["r2"], "sweep": -sw1}},
                                            {"spiral": {"pitch": 1.7, "from": uo["theta_entry"], "to": far, "mirror": True}}],
                                 "head": S(far) - S(uo["theta_entry"])}}
    del ut["pitch"]
    hs = traced_handles(dragon, ["--path", "uturn", "--pitch", "1.7", "--from", "50", "--to", "50"])
    write("path-uturn-as-pieces-state-t50", {"id": "path-uturn-as-pieces-state-t50",
          "source": "question 4's U-turn written as four pieces (closed forms from dragon uturn --json, 17 digits); the claim: dragon trace --path uturn at 50 s, all 224 handles to 6 decimals",
          "model": ut, "claim": {"kind": "state", "time": 50, "tolerance": 1e-6, "handles": hs}, "expect": "certified"})
    write("path-uturn-as-pieces-state-t50-1e-7", {"id": "path-uturn-as-pieces-state-t50-1e-7",
          "source": "the same claim at tolerance 1e-7: the 6-decimal values are up to 5e-7 off",
          "model": ut, "claim": {"kind": "state", "time": 50, "tolerance": 1e-7, "handles": hs}, "expect": "refuted"})
    # the contest's spiral as one piece: from 30 turns outside the start inward to one turn
    th0, thout = 2 * PI * 16, 2 * PI * 46
    b55 = 0.55 / (2 * PI)
    S55 = lambda th: 0.5 * b55 * (th * (1 + th * th) ** 0.5 + __import__("math").asinh(th))
    sp = {"path": {"pieces": [{"spiral": {"pitch": 0.55, "from": thout, "to": 2 * PI}}], "head": S55(thout) - S55(th0)}}
    hs = traced_handles(dragon, ["--from", "300", "--to", "300"])
    write("path-spiral-as-piece-state-t300", {"id": "path-spiral-as-piece-state-t300",
          "source": "question 1's spiral written as one piece (pitch 0.55, from 92 pi inward; the head at the start turn's arc length); the claim: dragon trace at 300 s, all 224 handles to 6 decimals",
          "model": sp, "claim": {"kind": "state", "time": 300, "tolerance": 5e-7, "handles": hs}, "expect": "certified"})
    write("path-spiral-as-piece-state-t300-1e-7", {"id": "path-spiral-as-piece-state-t300-1e-7",
          "source": "the same claim at tolerance 1e-7: the 6-decimal values are up to 5e-7 off",
          "model": sp, "claim": {"kind": "state", "time": 300, "tolerance": 1e-7, "handles": hs}, "expect": "refuted"})
    # a mixed troupe on the spiral: a wider head and one wide body bench, a short tail
    widths = [0.3] * 223
    widths[0], widths[5] = 0.36, 0.42
    lengths = [2.2] * 223
    lengths[0], lengths[222] = 3.41, 1.8
    mixed = {"lengths": lengths, "widths": widths}
    solver_on(mixed)
    mh = collide_json(dragon, tmp)
    write("mixed-troupe-first-collision", {"id": "mixed-troupe-first-collision",
          "source": "the contest's spiral with a head 0.36 m wide, body 5 0.42 m wide and a 1.8 m tail: first collision (dragon collide --case: [%.10f, %.10f] s)" % (mh["t_lo"], mh["t_hi"]),
          "model": mixed, "claim": {"kind": "first_collision", "time": float("%.9f" % mh["t_hi"]), "tolerance": 1e-8},
          "expect": "certified"})
    write("mixed-troupe-first-collision-contest-t", {"id": "mixed-troupe-first-collision-contest-t",
          "source": "the mixed troupe claimed at the contest's first collision, 412.4738376821 s: its own is 14 s earlier",
          "model": mixed, "claim": {"kind": "first_collision", "time": 412.4738376821, "tolerance": 1e-9}, "expect": "refuted"})
    os.remove(tmp)
    return 17


if __name__ == "__main__":
    main()
