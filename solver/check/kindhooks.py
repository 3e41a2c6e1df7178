"""The kinds' own parts of marking, the hooks their registry lines name (``Kind.own_marks``,
``Kind.apart``); everything else about their answers is any shape's, marked from the crossings
(:mod:`solver.check.points`, :mod:`solver.check.anyshape`).

* The plane (§1.1): the side the ray hits, front or back, read from the solution graph
  (``side``, from the sign of ``n·v``), and the answer's layout (its point, its t, its side).
  The point, t, "no intersection" and "the line lies in it" are any shape's.
* The box (§1.2): its points are told apart, where the ray enters and where it leaves (labelled
  ``enters … leaves …``, or in that order), and entry and exit swapped is its own mistake. t
  values read as P(t), a touch, a miss, a point behind the start and a point on a face's plane
  outside the box are any shape's.
"""

from __future__ import annotations

from ..core.crossings import Event
from ..parse.answer.pieces import Answer
from ..parse.answer.vocabulary import SIDES
from .labels import named, said_wrongly
from .marks import Context, Item, Marked, claim
from .points import touches

# ----- the plane: its side --------------------------------------------------------------------


def side(m: Marked, answer: Answer, ctx: Context) -> None:
    """The side, where the question asks it or the answer says it; the expected answer laid
    out as the notes give it: the point, t = …, the side."""
    if not m.expected or m.expected[0][0] != "points":  # the line meets the plane nowhere
        return
    point, t, side = ctx.graph.get("points")[0], ctx.graph.get("t")[0], ctx.graph.get("side")
    m.expected[:1] = [("point", point), ("t", t)]
    piece = _side_word(answer)
    ask = ctx.asks("side")
    if not ask and piece is None:
        return
    m.expected.append(("side", side))
    if claim(m, ctx, "side", piece, asked=ask):
        return
    if piece is not None:
        m.add("wrong-side", "side", side, given=piece.text, n_dot_v=ctx.graph.get("n·v"))
    elif any(p.kind in ("point", "number") for p in answer.pieces) or "miss" not in answer.words():
        m.add("missing-part", "side", "side")


def side_said(m: Marked, answer: Answer, ctx: Context) -> None:
    """A side the answer names where the question does not ask it, on any shape whose graph
    has one (a triangle: front where n·v < 0): right, it weighs nothing; wrong, it counts
    against, as on a plane."""
    piece = _side_word(answer)
    side = ctx.graph.get("side")
    if piece is None or side is None or not m.expected or m.expected[0][0] != "points":
        return
    if not claim(m, ctx, "side", piece, asked=False):
        m.add("wrong-side", "side", side, given=piece.text, n_dot_v=ctx.graph.get("n·v"))


def _side_word(answer: Answer):
    return next((p for p in answer.pieces if p.kind == "word" and p.value in SIDES), None)


# ----- the box: entry and exit ----------------------------------------------------------------


class EntryExit:
    """The box's crossings told apart: ``entry`` and ``exit`` (one ``point`` for a touch). Its
    labels are the parts the question asks, so a point under the other end's label is wrong.
    ``Kind.apart``'s interface is the set's (:class:`solver.check.labels.AsSet`): ``pair``,
    ``fits``, ``misplaced``, ``labelled`` and ``asks_labels``."""

    asks_labels = True

    @staticmethod
    def pair(items: list[Item], want: tuple, roots: tuple, ctx: Context):
        """(each part's name and crossing, the item given for each, the items left): labelled
        items to their parts; every other item (an unlabelled list claims no order, and a
        labelled one whose part is taken, or not there: the ray starts inside) to the part it
        is, by value; the rest in order (the first given is the entry)."""
        if touches(roots):
            names = [("point", roots[0])]
        else:
            names = [("exit" if h.event is Event.LEAVE else "entry", h) for h in want]
        wanted = [n for n, _ in names]
        slots: dict[str, Item] = {}
        for item in items:
            name = named(item, names)
            if name in wanted and name not in slots:
                slots[name] = item
        left = [item for item in items if item not in slots.values()]
        for name, hit in names:
            found = next((g for g in left if g.matches(hit.t, hit.point, ctx.rules)), None)
            if name not in slots and found is not None:
                slots[name] = found
                left.remove(found)
        for name in wanted:
            if name not in slots and left:
                slots[name] = left.pop(0)
        return names, slots, left

    @staticmethod
    def fits(item: Item, name: str, hit, names) -> bool:
        """Whether the item's label is its part's (a touch's one point: any label)."""
        telling = item.label in ("entry", "exit", "first")
        return name == "point" or not telling or named(item, names) == name

    @staticmethod
    def misplaced(m: Marked, name: str, item: Item, names, slots, ctx: Context) -> bool:
        """Entry and exit swapped (both, said once; or the one given): the box's own diagnosis,
        against where the line enters and leaves whichever the reading."""
        roots = ctx.graph.crossings.items
        if touches(roots) or name not in ("entry", "exit"):
            return False
        ends = {"entry": roots[0], "exit": roots[-1]}
        other = "exit" if name == "entry" else "entry"
        if item.matches(ends[other].t, ends[other].point, ctx.rules) is None:
            return False
        points = dict(entry=roots[0].point, exit=roots[-1].point)
        back = slots.get(other)
        if (
            len(names) == 2
            and back is not None
            and back.matches(ends[name].t, ends[name].point, ctx.rules)
        ):
            if name == "entry":  # both swapped: said once
                m.add("entry-exit-swapped", None, **points)
            return True
        said_wrongly(m, other, name, ctx)
        return True

    @staticmethod
    def labelled(m: Marked, wrong: list, ctx: Context) -> None:
        """Each point under the other end's label (its part is wrong): said so."""
        for name, _, _ in wrong:
            said_wrongly(m, name, name, ctx)


ENTRY_EXIT = EntryExit()
