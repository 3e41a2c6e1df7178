"""The box's own part of an answer (§1.2): its points are told apart, where the ray enters and
where it leaves (labelled ``enters … leaves …``, or in that order), and entry and exit swapped
is its own mistake. Everything else (t values read as P(t), a touch, a miss, a point behind the
start, a point on a face's plane outside the box) is any shape's, marked from the crossings
(:mod:`solver.check.points`); this is named on the box's registry line (``Kind.apart``)."""

from __future__ import annotations

from ..core.crossings import Event
from .marks import Context, Item, Marked
from .points import touches


class EntryExit:
    """The box's crossings told apart: ``entry`` and ``exit`` (one ``point`` for a touch)."""

    @staticmethod
    def pair(items: list[Item], want: tuple, roots: tuple, ctx: Context):
        """(each part's name and crossing, the item given for each, the items left): labelled
        items to their parts, the rest in order (the first given is the entry)."""
        if touches(roots):
            names = [("point", roots[0])]
        else:
            names = [("exit" if h.event is Event.LEAVE else "entry", h) for h in want]
        wanted = [n for n, _ in names]
        slots: dict[str, Item] = {}
        for item in items:
            name = "entry" if item.label == "first" else item.label
            if name in wanted and name not in slots:
                slots[name] = item
        left = [item for item in items if item not in slots.values()]
        for name in wanted:
            if name not in slots and left:
                slots[name] = left.pop(0)
        return names, slots, left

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
        m.add("entry-exit-swapped", name, "one" if name == "entry" else "one-exit", **points)
        return True


ENTRY_EXIT = EntryExit()
