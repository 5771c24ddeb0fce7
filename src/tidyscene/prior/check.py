"""The commonsense check: does a judge put everyday things where people keep them?

``data/commonsense_check.yaml`` is a plain five-room house (kitchen with fridge, counter,
cabinets, sink, stove and dishwasher; bathroom; bedroom; living room; home office) and 113
everyday objects, each with the places where it is acceptable. For each object the judge rates
every receptacle of the house (placement wording); the object passes when its top-rated place is
acceptable (ties broken by place id, as the planner breaks them). The file was written before
any prior-v2 design was chosen and steers nothing: designs are chosen by cross-validation on
Housekeep's train objects.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import yaml

from tidyscene.errors import InputError
from tidyscene.judging import Judge, JudgeRequest
from tidyscene.prior.texts import phrase

CHECK_FILE = Path(__file__).resolve().parent / "data" / "commonsense_check.yaml"


@dataclass(frozen=True)
class CheckSet:
    places: tuple[tuple[str, str], ...]  # (room, receptacle)
    objects: dict[str, frozenset[tuple[str, str]]]  # object -> acceptable places


@dataclass
class CheckResult:
    top1: float
    passed: int
    total: int
    misses: dict[str, str] = field(default_factory=dict)  # object -> its wrong top place

    def as_dict(self) -> dict:
        return {
            "top1": round(self.top1, 4),
            "passed": self.passed,
            "total": self.total,
            "misses": self.misses,
        }


def load_check(path: str | Path = CHECK_FILE) -> CheckSet:
    file = str(path)
    try:
        data = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as e:
        raise InputError(f"cannot read the check set ({e})".splitlines()[0], file=file) from None
    if not isinstance(data, dict) or not isinstance(data.get("house"), dict):
        raise InputError("expected a mapping with 'house'", file=file, path="$.house")
    if not isinstance(data.get("objects"), dict) or not data["objects"]:
        raise InputError("expected a mapping of objects", file=file, path="$.objects")
    places = tuple((str(r), str(c)) for r, recs in data["house"].items() for c in recs)
    known = set(places)
    objects = {}
    for obj, acc in data["objects"].items():
        ok = set()
        for p in acc or []:
            room, _, rec = str(p).partition("/")
            if (room, rec) not in known:
                raise InputError(f"unknown place {p!r}", file=file, path=f"$.objects.{obj}")
            ok.add((room, rec))
        if not ok:
            raise InputError("no acceptable place", file=file, path=f"$.objects.{obj}")
        objects[str(obj)] = frozenset(ok)
    return CheckSet(places=places, objects=objects)


def run_check(judge: Judge, check: CheckSet | None = None) -> CheckResult:
    check = check or load_check()
    reqs = []
    for obj in check.objects:
        for room, rec in check.places:
            reqs.append(
                JudgeRequest(
                    wording="place",
                    subject_id=obj,
                    subject_category=obj,
                    subject_text=phrase(obj),
                    place_id=f"{room}/{rec}",
                    place_category=rec,
                    room_category=room,
                    place_text=f"{phrase(rec)} in the {phrase(room)}",
                )
            )
    scores = [j.score for j in judge.rate(reqs)]
    n = len(check.places)
    passed, misses = 0, {}
    for k, (obj, ok) in enumerate(check.objects.items()):
        row = scores[k * n : (k + 1) * n]
        best = min(range(n), key=lambda i: (-round(row[i], 2), "/".join(check.places[i])))
        if check.places[best] in ok:
            passed += 1
        else:
            misses[obj] = "/".join(check.places[best])
    total = len(check.objects)
    return CheckResult(top1=passed / total, passed=passed, total=total, misses=misses)
