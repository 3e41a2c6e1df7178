"""The diagnosis codes of the checker, in one place (documented in docs/diagnoses.md)."""

#: every diagnosis code, stable: a code is never renamed or given a new meaning (STACK's answer
#: notes); docs/checking.md says what each means
CODES = (
    "far-root",
    "behind-start",
    "behind-only",
    "missing-root",
    "extra-root",
    "wrong-side",
    "reflected-sign",
    "incoming-not-reflected",
    "not-unit",
    "normal-not-unit",
    "wrong-divisor",
    "inward-normal",
    "not-on-object",
    "not-on-ray",
    "entry-exit-swapped",
    "miss-claimed",
    "hit-claimed",
    "touch-claimed",
    "cross-claimed",
    "coordinate",
    "rounding",
    "wrong-value",
    "missing-part",
    "follow-through",
)
