"""A class's answers marked at once: the answers file read row by row (``batchio``,
``batchstream``), each row marked by the judge (:mod:`solver.check`) in ``batch``, the marks
kept as aggregates (``tally``, ``rows``), the report, summary and gradebook (``report``), and
the optional ``working`` column (``workings``)."""
