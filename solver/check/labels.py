"""An answer's points paired with the crossings, and the labels the answer gives them (``enters``,
``leaves``, ``first``) judged against what each crossing is: the engine's ``event`` (the line
enters or leaves the solid there) and which crossing the ray itself reaches first, never decided
here. A point that is right under a label that is not true of it is right as a point, and its
label is wrong: where the labels are the parts the question asks (the box's entry and exit,
:mod:`solver.check.kindhooks`) the part is wrong; where the points are a set (a sphere, a
cylinder), the label is a claim the answer makes beside the point, marked as a wrong part that
was not asked (the scoring rule's 3).
"""

from __future__ import annotations

from ..core.crossings import Crossing, Event
from ..words import noun
from .marks import Context, Item, Marked, nearest_pairs
from .verdict import Part

#: the label each event calls for, where the event tells one
_CALLS = {Event.ENTER: "entry", Event.LEAVE: "exit"}


def named(item: Item, names) -> str | None:
    """The part an item's label names among ``names`` (each part's name and crossing): entry,
    exit, or, for ``first``, the part of the first crossing the ray itself reaches."""
    if item.label != "first":
        return item.label
    return next((n for n, h in names if h.ahead), "entry")


def _ends(roots: tuple) -> dict:
    """Where the line enters and leaves the solid, and the sentences' values for them."""
    entry, exit_ = roots[0], roots[-1]
    return dict(entry=entry.point, exit=exit_.point, t_entry=entry.t, t_exit=exit_.t)


def one_variant(name: str, roots: tuple, prefix: str = "") -> str:
    """The sentence for one point given under the other end's label (``name`` is the part it
    is): the exit called the entry (``one``; ``shape-inside`` when the ray starts inside,
    entering only behind its start), or the entry called the exit (``one-exit``)."""
    if name == "entry":
        return f"{prefix}one-exit"
    return "shape-inside" if not roots[0].ahead else f"{prefix}one"


def said_wrongly(m: Marked, name: str, part: str | None, ctx: Context, prefix: str = "") -> None:
    """The ``entry-exit-swapped`` sentence for one point whose label is the other end's."""
    roots = ctx.graph.crossings.items
    variant = one_variant(name, roots, prefix)
    m.add("entry-exit-swapped", part, variant, shape=noun(ctx.shape.kind), **_ends(roots))


class AsSet:
    """The points of an answer paired with the crossings as a set: each crossing with a point
    given that is it, in any order; the rest with the wrong points nearest them. A label is the
    answer's claim beside its point (not asked): ``enters`` at a crossing where the line leaves
    the solid, or ``leaves`` where it enters, is a wrong part."""

    asks_labels = False

    @staticmethod
    def pair(items: list[Item], want: tuple, roots: tuple, ctx: Context):
        """(each part's name and crossing, the item given for each part, the items left)."""
        names = [(_name(i, len(want)), h) for i, h in enumerate(want, 1)]
        left, slots = list(items), {}
        for name, hit in names:
            found = next((g for g in left if g.matches(hit.t, hit.point, ctx.rules)), None)
            if found is not None:
                left.remove(found)
                slots[name] = found
        unmatched = [(n, h) for n, h in names if n not in slots]
        for name, item in nearest_pairs(
            unmatched, [g for g in left if not behind(g, roots, want, ctx)]
        ).items():
            left.remove(item)
            slots[name] = item
        return names, slots, left

    @staticmethod
    def fits(item: Item, name: str, hit: Crossing, names) -> bool:
        """Whether ``enters`` or ``leaves`` is true of the crossing (``first`` is its own part,
        marked against the first hit: :func:`solver.check.points.diagnose_first`)."""
        calls = _CALLS.get(hit.event)
        return calls is None or item.label not in ("entry", "exit") or item.label == calls

    @staticmethod
    def misplaced(m: Marked, name: str, item: Item, names, slots, ctx: Context) -> bool:
        """A point labelled ``enters`` (or ``leaves``) that is not its part's crossing but
        where the line leaves (enters) the solid: said so (the part is wrong)."""
        roots = ctx.graph.crossings.items
        other = _CALLS.get(
            next((h.event for h in roots if item.matches(h.t, h.point, ctx.rules)), None)
        )
        if item.label not in ("entry", "exit") or other is None or other == item.label:
            return False
        said_wrongly(m, other, name, ctx, "shape-")
        return True

    @staticmethod
    def labelled(m: Marked, wrong: list, ctx: Context) -> None:
        """Each right point under a label not true of it: a wrong part (not asked) beside it,
        with the sentence; the two ends' labels swapped, said once."""
        for name, item, hit in wrong:
            m.parts.append(_label_part(name, item, hit))
        roots = ctx.graph.crossings.items
        if {(i.label, h.event) for _, i, h in wrong} == {
            ("entry", Event.LEAVE),
            ("exit", Event.ENTER),
        }:
            m.add("entry-exit-swapped", None, "shape", shape=noun(ctx.shape.kind), **_ends(roots))
            return
        for name, _, hit in wrong:
            said_wrongly(m, _CALLS[hit.event], name.replace("point", "label"), ctx, "shape-")


def _label_part(name: str, item: Item, hit: Crossing):
    label = name.replace("point", "label")
    return Part(label, _CALLS[hit.event], item.label, False, "wrong", asked=False)


SET = AsSet()


def _name(i: int, count: int) -> str:
    return f"point {i}" if count > 1 else "point"


def behind(item: Item, roots: tuple, want: tuple, ctx: Context) -> Crossing | None:
    """The root behind the ray's start that the item is, when the reading leaves it out."""
    for hit in roots:
        if hit not in want and not hit.ahead and item.matches(hit.t, hit.point, ctx.rules):
            return hit
    return None


def repeats(item: Item, slots: dict) -> bool:
    """Whether the item is a point already given for a part, under another label (the same
    point twice is one point: a double root)."""
    return any(
        g.piece.kind == item.piece.kind and g.piece.value == item.piece.value
        for g in slots.values()
    )


__all__ = ["SET", "AsSet", "behind", "named", "repeats", "said_wrongly"]
