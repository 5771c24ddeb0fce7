"""Choosing the safe-move rules: replayed over a grid on the train-house tables
(:mod:`tidyscene.trust.tables`), chosen by a rule declared before the grid ran,
leave-one-house-out.

The grid: margin x target bar x lead (the target must beat the best place of another kind by
``lead``); with the lead off, margin x bar x room margin (another room needs more) x second
opinion (the prior's parts -- the score without the knowledge table -- for every target or the
knowledge-led ones); and with the room margin 0, each second opinion also with the knowledge
table's places (``known``). The detection threshold stays the method's calibrated 50.

The selection (:func:`choose`): among the settings that fix at least :data:`FIXED_SHARE` of
what the base rule fixes (:func:`choose_base`: the best F0.5 of the margin x bar x lead grid
among those that meet :data:`TARGETS`) and move misplaced objects at least as often, the
highest share of moves to a correct receptacle. Each train house is scored with the setting
chosen on the others; the setting chosen on all of them is the one to ship. What each
selection found, and when it was declared, is in ``docs/history.md`` and ``docs/history/rules/``.
"""

from __future__ import annotations

import time
from functools import partial

from tidyscene.aeg.safety import LEAD_KINDS, Rules, eligible_places
from tidyscene.trust.tables import object_fold_of, open_tables, tabulate

#: no 0: an object moves only to a place better "with a margin"
MARGINS = (10.0, 20.0, 30.0, 40.0, 50.0)
BARS = (50.0, 60.0, 70.0, 80.0, 90.0)
LEADS = (5.0, 10.0, 15.0, 20.0, 30.0)
ROOM_MARGINS = (0.0, 10.0, 20.0, 30.0)
AGREES = (0.0, 10.0, 20.0)
AGREE_BARS = (0.0, 30.0, 50.0)
#: the selection's floor: a rule may not fix fewer than this share of what the base rule fixes.
#: :func:`choose_share` scans :data:`SHARES` held out by house and object fold (``cv
#: choose_floor``): a measurement; the floor itself stays this value
FIXED_SHARE = 0.75
SHARES = (0.75, 0.70, 0.65, 0.60, 0.55, 0.50, 0.45, 0.40, 0.35, 0.30, 0.25)
#: the targets: the selection prefers settings that meet them on the training houses
TARGETS = {"moved_misplaced": 0.85, "moved_correct": 0.60}
#: the objective weighs precision (a move goes to a correct place) twice as much as recall
#: (a misplaced object is fixed): a wrong move costs a person more than a missed one
BETA = 0.5

#: a setting: (margin, bar, lead kind, lead, room margin, second opinion, agree, agree bar,
#: the table's places)
Setting = tuple[float, float, str, float, float, str, float, float, bool]
KEYS = ("margin", "bar", "lead_kind", "lead", "room_margin", "second", "agree", "agree_bar",
        "known")
#: tie order of the kinds, broader kind first (declared with the selection)
_KIND_RANK = {"none": 0, "place": 1, "receptacle": 2, "room": 3}


def replay(rows: list[dict], threshold: float, rules: Rules | None) -> dict[str, int]:
    """The safe-move rules (``None``: no rules, every flagged object goes to the judge's best)
    on tabulated scores, through the planner's own :func:`~tidyscene.aeg.safety.eligible_places`:
    counts of moves, correct moves, fixes, moves to a worse place."""
    n = {"moved": 0, "moved_misplaced": 0, "moved_correct": 0, "misplaced": 0, "fixed": 0,
         "worse": 0}
    for r in rows:
        n["misplaced"] += r["misplaced"]
        if r["detect"] > threshold or not r["scores"]:
            continue
        order = r.get("_order")
        if order is None:
            order = r["_order"] = sorted(r["scores"], key=lambda k: (-r["scores"][k], k))
        if rules is not None:
            order = eligible_places(order, r["scores"], r["here"], r["cats"], lambda: False,
                                    rules, threshold=threshold, room=r["rooms"],
                                    here_room=r["room"],
                                    parts=r.get("parts"), here_parts=r.get("here_parts")).places
            if not order:
                continue
        to = order[0]
        n["moved"] += 1
        n["moved_misplaced"] += r["misplaced"]
        ok = to in r["correct"]
        n["moved_correct"] += ok
        n["fixed"] += ok and r["misplaced"]
        n["worse"] += r["scores"][to] < r["here"]
    return n


def fbeta(n: dict[str, int], beta: float = BETA) -> float:
    p = n["moved_correct"] / n["moved"] if n["moved"] else 0.0
    rc = n["fixed"] / n["misplaced"] if n["misplaced"] else 0.0
    b2 = beta * beta
    return (1 + b2) * p * rc / (b2 * p + rc) if p + rc else 0.0


def _sum(ns: list[dict[str, int]]) -> dict[str, int]:
    return {k: sum(n[k] for n in ns) for k in ns[0]}


def rates(n: dict[str, int]) -> dict[str, float | int | None]:
    def r(a: str, b: str) -> float | None:
        return round(n[a] / n[b], 3) if n[b] else None

    return {"moved": n["moved"], "moved_misplaced": r("moved_misplaced", "moved"),
            "moved_correct": r("moved_correct", "moved"), "fixed": r("fixed", "misplaced"),
            "f": round(fbeta(n), 3), "worse": n["worse"]}


def meets(n: dict[str, int]) -> bool:
    rt = rates(n)
    return all((rt[k] or 0.0) >= v for k, v in TARGETS.items())


def grid() -> list[Setting]:
    """Margin x bar x lead (lead 0 is the rule off, kind "none"); with the lead off, margin x
    bar x room margin x second opinion (off, or always / knowledge x agree x agree bar); with
    the room margin 0, each of the latter also with the table's places (``known``)."""
    kinds = [("none", 0.0)] + [(k, x) for k in LEAD_KINDS for x in LEADS]
    old = [(m, b, k, x, 0.0, "off", 0.0, 0.0, False) for m in MARGINS for b in BARS
           for k, x in kinds]
    seconds = [("off", 0.0, 0.0)] + [(w, a, ab) for w in ("always", "knowledge")
                                     for a in AGREES for ab in AGREE_BARS]
    new = [(m, b, "none", 0.0, rm, w, a, ab, False) for m in MARGINS for b in BARS
           for rm in ROOM_MARGINS for w, a, ab in seconds if rm or w != "off"]
    known = [(m, b, "none", 0.0, 0.0, w, a, ab, True) for m in MARGINS for b in BARS
             for w, a, ab in seconds]
    return old + new + known


def is_base(st: Setting) -> bool:
    """A setting of the margin x bar x lead grid (no room margin, no second opinion)."""
    return st[4] == 0 and st[5] == "off" and not st[8]


def rules_of(setting: Setting) -> Rules:
    m, b, k, x, rm, w, a, ab, kn = setting
    return Rules(margin=m, target_bar=b, lead=x, lead_kind="place" if k == "none" else k,
                 room_margin=rm, second=w, agree=a, agree_bar=ab, known=kn)


def choose_base(settings: list, counts) -> Setting:
    """The base rule over the margin x bar x lead grid: among the settings whose rates meet
    :data:`TARGETS`, the highest F0.5; if none does, the highest F0.5. Ties: larger lead,
    margin, bar, then broader kind."""
    base = [st for st in settings if is_base(st)]
    ok = [st for st in base if meets(counts(st))] or base
    return max(ok, key=lambda st: (round(fbeta(counts(st)), 6), st[3], st[0], st[1],
                                   _KIND_RANK[st[2]]))


def _rate(n: dict[str, int], k: str) -> float:
    return n[k] / n["moved"] if n["moved"] else 0.0


def choose(settings: list, counts, share: float = FIXED_SHARE) -> Setting:
    """The declared rule: among the settings that fix at least ``share`` of what
    :func:`choose_base`'s setting fixes and move misplaced objects at least as often, the
    highest share of moves to a correct receptacle. Ties: more fixed, then the base's tie order
    (larger lead, margin, bar, broader kind), then no second opinion before one and a smaller
    room margin. The base setting qualifies, so the rule can choose no change."""
    nb = counts(choose_base(settings, counts))
    ok = [st for st in settings
          if counts(st)["fixed"] >= share * nb["fixed"]
          and _rate(counts(st), "moved_misplaced") >= _rate(nb, "moved_misplaced")]
    return max(ok, key=lambda st: (round(_rate(counts(st), "moved_correct"), 9),
                                   counts(st)["fixed"], st[3], st[0], st[1], _KIND_RANK[st[2]],
                                   st[5] == "off", -st[4], -st[6], -st[7], not st[8]))


def _counts(per: dict, names: list):
    """The counts of a setting summed over the tables ``per[name]`` of ``names`` (houses or
    (house, object fold) cells), as :func:`choose` asks for them."""
    return lambda st: _sum([per[x][st] for x in names])


def _merged(tables: list[dict], settings: list) -> dict:
    """Per setting, the sum of several tables' counts (a house from its cells, ...)."""
    return {st: _sum([t[st] for t in tables]) for st in settings}


def choose_share(settings: list, per: dict, cells: list[tuple[str, int]]
                 ) -> tuple[float, list[dict]]:
    """The largest share of :data:`SHARES` whose held-out rates meet :data:`TARGETS`; if none
    does, the share with the best pooled held-out moved-correct rate (ties to the larger share).
    Held out means each (house, object fold) cell is scored with :func:`choose` at that share on
    the cells of the *other* houses and the *other* folds, and the held-out cells' counts are
    pooled: the train objects are in every train house, so holding out the house alone lets the
    rule be chosen on the very objects it is scored on. Returns the share and the scan."""
    scan = []
    for s in SHARES:
        held = [per[c][choose(settings, _counts(per, [x for x in cells
                                                      if x[0] != c[0] and x[1] != c[1]]), s)]
                for c in cells]
        n = _sum(held)
        scan.append({"share": s, "meets": meets(n), **rates(n)})
    ok = [r for r in scan if r["meets"]]
    if ok:
        return ok[0]["share"], scan
    return max(scan, key=lambda r: (r["moved_correct"] or 0.0, r["share"]))["share"], scan


def setting_dict(st: Setting) -> dict:
    return dict(zip(KEYS, st, strict=True))


def of_rules(r: Rules) -> Setting:
    return (r.margin, r.target_bar, r.lead_kind if r.lead else "none", r.lead, r.room_margin,
            r.second, r.agree, r.agree_bar, r.known)


def rule_settings(c: dict) -> dict:
    """A chosen setting (:func:`setting_dict`) as :class:`~tidyscene.aeg.settings.Settings`
    fields."""
    r = rules_of(tuple(c[k] for k in KEYS))
    out = {"margin": r.margin, "target_bar": r.target_bar, "lead": r.lead, "lead_kind": r.lead_kind,
           "room_margin": r.room_margin, "second": r.second, "known": r.known}
    if r.second != "off":  # else unused: the settings keep their defaults (Settings.check)
        out |= {"agree": r.agree, "agree_bar": r.agree_bar}
    return out


# ---------------------------------------------------------------------------- cv
def _cells(halves: dict) -> dict:
    """Each half's tables regrouped per (house, object fold) cell: a house's counts are its
    cells' sums, and the fixes floor is chosen with both the house and the objects held out."""
    fold_of = object_fold_of()
    cell_rows: dict[str, dict[tuple[str, int], list[list[dict]]]] = {}
    for name, data in halves.items():
        cell_rows[name] = {}
        for h, eps in data.items():
            for rows in eps:
                by: dict[int, list[dict]] = {}
                for r in rows:
                    by.setdefault(fold_of(r["category"]), []).append(r)
                for f, part in by.items():
                    cell_rows[name].setdefault((h, f), []).append(part)
    return cell_rows


def cv(per_house: int, llm: str | None = None, oof: bool = True,
       tables=None, unseen_gate: bool = False, synthetic: bool = False,
       choose_floor: bool = False) -> dict:
    """Tabulate, replay the grid per house, choose (:func:`choose`) with leave-one-house-out and
    on all train houses. ``choose_floor``: the fixes floor is chosen first, by
    :func:`choose_share` (else :data:`FIXED_SHARE`). ``unseen_gate``: the counts of every house
    and setting are the sums of the normal out-of-fold tables and the gate-open ones (each train
    object judged once as itself and once as an unseen object would be,
    :func:`~tidyscene.trust.tables.fold_judges`); both halves are reported."""
    from tidyscene.aeg.detect import THRESHOLD

    tab = tabulate(llm, per_house, oof, tables, synthetic=synthetic)
    halves = {"normal": tab["houses"]}
    if unseen_gate:
        halves["gate_open"] = tabulate(llm, per_house, oof, open_tables(tables),
                                       unseen_gate=True, synthetic=synthetic)["houses"]
    t0 = time.perf_counter()
    settings = grid()
    per_cell = {
        name: {c: {st: _sum([replay(rows, THRESHOLD, rules_of(st)) for rows in eps])
                   for st in settings}
               for c, eps in by_cell.items()}
        for name, by_cell in _cells(halves).items()
    }
    per_half = {name: {h: _merged([n for c, n in per_cell[name].items() if c[0] == h],
                                  settings) for h in halves[name]}
                for name in halves}
    hs = list(tab["houses"])
    per = {h: _merged([p[h] for p in per_half.values()], settings) for h in hs}
    cells = sorted({c for p in per_cell.values() for c in p})
    per_c = {c: _merged([p[c] for p in per_cell.values() if c in p], settings) for c in cells}
    counts = partial(_counts, per)

    def whole(rules) -> dict:
        n = {name: _sum([replay(rows, THRESHOLD, rules) for eps in data.values()
                         for rows in eps]) for name, data in halves.items()}
        return {"pooled": _sum(list(n.values())), **n}

    def split(st: Setting) -> dict:
        return {name: rates(_sum([per_half[name][h][st] for h in hs])) for name in halves}

    share, share_scan = (choose_share(settings, per_c, cells) if choose_floor
                         else (FIXED_SHARE, []))
    folds, held, base_held = _held_out(settings, hs, per, per_half, counts, share)
    st = choose(settings, counts(hs), share)
    b = choose_base(settings, counts(hs))
    shipped = Rules()
    unsafe, on_main = whole(None), whole(shipped)
    return {
        "llm": tab["llm"], "judge": tab["judge"], "out_of_fold": tab["out_of_fold"],
        "episodes_per_house": tab["episodes_per_house"], "unseen_gate": unseen_gate,
        "rows": sum(len(rows) for eps in tab["houses"].values() for rows in eps),
        "fixed_share": share, "share_scan": share_scan,
        "folds": folds,
        "cv_pooled": rates(_sum(held["pooled"])),
        "cv_pooled_halves": {name: rates(_sum(held[name])) for name in halves},
        "cv_pooled_base": rates(_sum(base_held)),
        "unsafe": rates(unsafe["pooled"]),
        "on_main": {**setting_dict(of_rules(shipped)), **rates(on_main["pooled"]),
                    "halves": {name: rates(on_main[name]) for name in halves}},
        "chosen": {**setting_dict(st), "met_targets": meets(counts(hs)(st)),
                   **rates(counts(hs)(st)), "halves": split(st)},
        "base": {**setting_dict(b), "met_targets": meets(counts(hs)(b)), **rates(counts(hs)(b)),
                 "halves": split(b)},
        "grid_seconds": round(time.perf_counter() - t0, 1),
        "grid": [{**setting_dict(x), **rates(counts(hs)(x)), "halves": split(x)}
                 for x in settings],
    }


def _held_out(settings: list, hs: list[str], per: dict, per_half: dict, counts, share: float):
    """Leave-one-house-out: each house scored with the setting (and the base setting) chosen
    on the others; per fold its report, and the held-out counts pooled and per half."""
    folds = []
    held: dict[str, list] = {"pooled": [], **{name: [] for name in per_half}}
    base_held = []
    for h in hs:
        rest = [x for x in hs if x != h]
        st = choose(settings, counts(rest), share)
        n = per[h][st]
        held["pooled"].append(n)
        for name in per_half:
            held[name].append(per_half[name][h][st])
        b = choose_base(settings, counts(rest))
        base_held.append(per[h][b])
        folds.append({"held_out": h, **setting_dict(st),
                      "met_targets_on_rest": meets(counts(rest)(st)),
                      **rates(n), "base": {**setting_dict(b), **rates(per[h][b])},
                      "halves": {name: rates(per_half[name][h][st]) for name in per_half}})
    return folds, held, base_held
