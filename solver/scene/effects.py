"""Which effects a scene calls for, decided once from its materials and lights.

A tracer (exact or float) is assembled from this list: an effect that is not on it has no code
path in that tracer, so it cannot run. :class:`Counts` records how often each one ran, which is
how the tests prove that nothing the scene does not need is computed.
"""

from __future__ import annotations

from collections import Counter

from .model import Scene

LAMBERT = "lambert"
SHADOW = "shadow-ray"
REFLECTION = "reflection"
REFRACTION = "refraction"
TIR = "total-internal-reflection"
FRESNEL = "fresnel-split"
ALL_EFFECTS = (LAMBERT, SHADOW, REFLECTION, REFRACTION, TIR, FRESNEL)


def effects_for(scene: Scene) -> tuple[str, ...]:
    """The effects the scene's materials and lights can call for, in a fixed order.

    matte with lights → Lambert shading and shadow rays; mirror → reflection; glass →
    refraction (and total internal reflection, its other outcome); glass with ``fresnel`` →
    the split into reflected and refracted parts.
    """
    kinds = scene.material_kinds()
    wanted = set()
    if "matte" in kinds and scene.lights:
        wanted |= {LAMBERT, SHADOW}
    if "mirror" in kinds:
        wanted.add(REFLECTION)
    if "glass" in kinds:
        wanted |= {REFRACTION, TIR}
        if any(p.material.fresnel for p in scene.primitives if p.material.kind == "glass"):
            wanted.add(FRESNEL)
    return tuple(e for e in ALL_EFFECTS if e in wanted)


class Counts(Counter):
    """How many times each effect (and each intersection test) ran."""

    def effects(self) -> dict[str, int]:
        """Every effect's count, zeros included, in the fixed order."""
        return {e: self.get(e, 0) for e in ALL_EFFECTS}
