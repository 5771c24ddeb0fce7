"""What a household's examples say about an object: per-receptacle prototypes in a centred space.

The user's examples are few (TidyBot: 1-3 per receptacle) and their sorting criterion is
personal -- by category, by attribute (metal vs plastic), by function, by subcategory (winter
clothes vs shirts). Plain MiniLM cosine to the nearest example (the nearest-neighbour baseline)
is dominated by what *all* the objects of a room share ("they are all clothes"). Two steps make
the evidence about what *distinguishes* the user's groups:

* **centring**: subtract the mean embedding of every object in play (the examples and the
  scene's carriables, i.e. unlabelled objects too) before taking cosines, so the shared
  component cancels;
* **prototypes**: compare with the normalised mean of each receptacle's examples rather than
  with single examples, so one odd example does not decide.

The receptacles with examples get ``Q = softmax(tau * cos(object, prototype))``. Whether the
examples speak for the object at all is a separate question, answered with plain cosines (no
centring, which makes similarities relative): its most alike example must be at least as like
it as (a) two household objects with no correct place in common typically are (``speaks_at``,
the median over Housekeep train-split pairs) and (b) its ``speaks_rank``-th most alike object
in play. ``g = sigmoid((likeness - bar) / speaks_width)``; where it is low the commonsense
judge decides (see :mod:`tidyscene.prefs.judge`). (b) is what keeps one correction in a house
from pulling every object: MiniLM rates many unrelated short phrases 0.3-0.4 alike, so an
absolute bar alone lets "laptop" follow an "apple" example. The design and ``tau`` are chosen
on the even TidyBot scenarios (:mod:`tidyscene.bench.prefs_fit`); they ship in
``weights/prefs-v1.json``.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

WEIGHTS = Path(__file__).resolve().parent / "weights" / "prefs-v1.json"
#: the aspects an explanation can name: the phrasing under which the object is most alike
ASPECTS: dict[str, str] = {
    "kind": "{} is a kind of",
    "material": "{} is made of",
    "use": "{} is used for",
}


@dataclass(frozen=True)
class Params:
    """The design of the example evidence (what :mod:`tidyscene.bench.prefs_fit` chooses)."""

    phrasings: tuple[str, ...] = ("{}",)
    center: bool = True
    prototype: bool = True  # False: nearest single example (the baseline's rule)
    tau: float = 10.0
    speaks_at: float = 0.2
    speaks_width: float = 0.02
    speaks_rank: int = 5
    notes: dict[str, object] = field(default_factory=dict, compare=False)

    def to_json(self) -> dict[str, object]:
        d = asdict(self)
        d["phrasings"] = list(self.phrasings)
        return d


def load_params(path: str | Path = WEIGHTS) -> Params:
    d = json.loads(Path(path).read_text(encoding="utf-8"))
    d["phrasings"] = tuple(d["phrasings"])
    return Params(**d)


def _unit(x: np.ndarray) -> np.ndarray:
    n = np.linalg.norm(x, axis=-1, keepdims=True)
    return x / np.maximum(n, 1e-9)


#: From this many texts to embed at once, a progress bar is drawn (on a terminal): a house
#: with 10,000 preference examples spent minutes here without a sign of life.
PROGRESS_FROM = 256
_CHUNK = 256


def _vectors(texts: Sequence[str], phrasing: str) -> np.ndarray:
    from tidyscene.llm.embeddings import embed

    phrased = [phrasing.format(t) for t in texts]
    if len(phrased) < PROGRESS_FROM:
        return embed(phrased)
    from tqdm import tqdm

    from tidyscene.bars import bar_options

    # drawn on a terminal only, like every bar of the CLI
    with tqdm(total=len(phrased), desc="embedding preference examples", unit="text",
              **bar_options()) as bar:
        parts = []
        for i in range(0, len(phrased), _CHUNK):
            parts.append(embed(phrased[i:i + _CHUNK]))
            bar.update(len(parts[-1]))
    return np.concatenate(parts)


@dataclass
class Evidence:
    """Similarities of each subject to each receptacle's examples (NaN: no example there)."""

    receptacles: tuple[str, ...]
    sims: np.ndarray  # (subjects, receptacles): cosine to the prototype, centred
    nearest: list[list[int]]  # per subject, per receptacle: example indices, most alike first
    likeness: np.ndarray  # (subjects,): plain cosine to the most alike example
    reference: np.ndarray  # (subjects,): plain cosine to the k-th most alike object in play
    #: (subjects, receptacles): plain cosine to the most alike example on each receptacle
    #: (NaN: no example there)
    likeness_at: np.ndarray | None = None

    def probabilities(self, p: Params) -> np.ndarray:
        """``Q``: (subjects, receptacles), 0 where a receptacle has no example."""
        if not self.sims.size or np.isnan(self.sims).all():
            return np.zeros_like(self.sims)
        z = np.where(np.isnan(self.sims), -np.inf, p.tau * np.nan_to_num(self.sims))
        z = z - z.max(axis=1, keepdims=True)
        e = np.exp(z)
        return e / e.sum(axis=1, keepdims=True)

    def speaks(self, p: Params) -> np.ndarray:
        """``g`` per subject: how much the examples speak for it (0..1)."""
        return self._speaks(self.likeness, p)

    def speaks_at_each(self, p: Params) -> np.ndarray:
        """``g`` per (subject, receptacle): how much each receptacle's own examples speak for
        the subject, by the same bar (0 where a receptacle has no example). The preference
        judge reads it for a rival receptacle: examples unlike the subject do not speak
        against another place (:mod:`tidyscene.prefs.judge`)."""
        if self.likeness_at is None:
            return np.zeros_like(self.sims)
        like = np.nan_to_num(self.likeness_at, nan=-np.inf)
        return self._speaks(like, p, self.reference[:, None])

    def _speaks(self, likeness: np.ndarray, p: Params, reference: np.ndarray | None = None
                ) -> np.ndarray:
        bar = np.maximum(self.reference if reference is None else reference, p.speaks_at)
        return 1.0 / (1.0 + np.exp(-(likeness - bar) / p.speaks_width))


def _max_per_receptacle(to_ex: np.ndarray, ex_recs: np.ndarray, r: int) -> np.ndarray:
    """(subjects, receptacles): the highest of ``to_ex``'s columns (examples) on each
    receptacle, NaN where it has none -- one pass over the examples sorted by receptacle."""
    out = np.full((to_ex.shape[0], r), np.nan)
    on = np.flatnonzero(ex_recs >= 0)
    if not on.size:
        return out
    order = on[np.argsort(ex_recs[on], kind="stable")]
    recs, starts = np.unique(ex_recs[order], return_index=True)
    out[:, recs] = np.maximum.reduceat(to_ex[:, order], starts, axis=1)
    return out


def evidence(
    subjects: Sequence[str],
    examples: Sequence[tuple[str, str]],
    receptacles: Sequence[str],
    context: Sequence[str] = (),
    p: Params | None = None,
) -> Evidence:
    """The examples' evidence for placing each subject on each receptacle.

    ``examples`` are ``(object words, receptacle)``; ``context`` are further unlabelled
    objects of the scene (they shape the centring).
    """
    p = p or Params()
    recs = tuple(receptacles)
    n, r = len(subjects), len(recs)
    sims = np.zeros((n, r))
    ex_objs = [o for o, _ in examples]
    ex_recs = np.array([recs.index(x) if x in recs else -1 for _, x in examples], dtype=int)
    covered = [k for k in range(r) if (ex_recs == k).any()]
    nearest: list[list[int]] = [[[] for _ in range(r)] for _ in range(n)]  # type: ignore[misc]
    if not n:
        return Evidence(recs, np.zeros((0, r)), [], np.zeros(0), np.zeros(0))
    if not covered:
        return Evidence(recs, np.full((n, r), np.nan), nearest, np.full(n, -1.0), np.zeros(n))
    pool = list(dict.fromkeys([*ex_objs, *subjects, *context]))
    plain = _vectors(pool, "{}")
    at = {t: i for i, t in enumerate(pool)}
    to_pool = plain[[at[t] for t in subjects]] @ plain.T  # (subjects, pool)
    for i, t in enumerate(subjects):
        to_pool[i, at[t]] = -np.inf  # not itself
    to_ex = to_pool[:, [at[t] for t in ex_objs]]  # (subjects, examples)
    same: dict[str, list[int]] = {}
    for j, t in enumerate(ex_objs):
        same.setdefault(t, []).append(j)
    for i, t in enumerate(subjects):  # an example with the subject's own words: alike
        to_ex[i, same.get(t, [])] = 1.0
    likeness = to_ex.max(axis=1)
    likeness_at = _max_per_receptacle(to_ex, ex_recs, r)
    k = min(p.speaks_rank, max(1, to_pool.shape[1] - 1))
    reference = np.sort(to_pool, axis=1)[:, ::-1][:, k - 1]
    per_phrase = []
    for phrasing in p.phrasings:
        pv = _vectors(pool, phrasing)
        if p.center:
            pv = _unit(pv - pv.mean(axis=0))
        ev = pv[[at[t] for t in ex_objs]]
        sv = pv[[at[t] for t in subjects]]
        cos = sv @ ev.T  # (subjects, examples)
        s = np.full((n, r), np.nan)
        if p.prototype:
            for k in covered:
                s[:, k] = sv @ _unit(ev[ex_recs == k].mean(axis=0))
        else:
            for k in covered:
                s[:, k] = cos[:, ex_recs == k].max(axis=1)
        per_phrase.append((s, cos))
    sims = np.mean([s for s, _ in per_phrase], axis=0)
    cos = np.mean([c for _, c in per_phrase], axis=0)
    for i in range(n):
        for k in covered:
            idx = np.flatnonzero(ex_recs == k)
            nearest[i][k] = [int(j) for j in idx[np.argsort(-cos[i, idx], kind="stable")]]
    return Evidence(recs, sims, nearest, likeness, reference, likeness_at)


def closest_aspect(subject: str, group: Sequence[str], others: Sequence[str]) -> str | None:
    """The aspect (``kind``, ``material``, ``use``) under which ``subject`` is most like
    ``group`` relative to ``others`` -- what an explanation may say the likeness is in."""
    if not group or not others:
        return None
    best, best_margin = None, -np.inf
    for name, phrasing in ASPECTS.items():
        v = _vectors([subject, *group, *others], phrasing)
        s, g, o = v[0], v[1 : 1 + len(group)], v[1 + len(group) :]
        margin = float((g @ s).max() - (o @ s).max())
        if margin > best_margin:
            best, best_margin = name, margin
    return best if best_margin > 0 else None
