"""Exports to where teachers mark: the catalogue and practice sets as a Moodle XML quiz.

``quiz_xml(exercises, course)`` (in :mod:`solver.export.moodle`) gives the text of the file;
``raysolve export moodle`` writes it.
"""
