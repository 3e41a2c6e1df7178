"""Golden tests: every example and exercise of the notes, solved by the engine and compared
with what the notes print — equal where the notes are right, the recorded erratum where not."""

import pytest

from solver import answers, catalogue

IDS = [
    "plane-example",
    "plane-exercise-1",
    "plane-exercise-2",
    "box-example-1",
    "box-example-2",
    "box-exercise",
    "sphere-example",
    "sphere-exercise-i",
    "sphere-exercise-ii",
    "sphere-exercise-iii",
    "reflect-example",
    "reflect-exercise",
    "normal-example-1",
    "normal-example-2",
    "reflect-sphere-example-1",
    "reflect-sphere-example-2",
]


def test_the_catalogue_holds_every_example_and_exercise_in_the_notes_order():
    assert list(catalogue.catalogue()) == IDS


@pytest.mark.parametrize("exercise_id", IDS)
def test_engine_gives_the_correct_answer(exercise_id):
    ex = catalogue.get(exercise_id)
    solution = ex.solve()
    for name, text in ex.answer.items():
        want = answers.read(name, text)
        got = answers.expected(solution, name)
        assert answers.equal(got, want), f"{exercise_id}: {name} is {got}, the answer says {want}"


@pytest.mark.parametrize("exercise_id", IDS)
def test_printed_values_agree_with_the_engine_unless_an_erratum_says_why_not(exercise_id):
    ex = catalogue.get(exercise_id)
    solution = ex.solve()
    for name, text in ex.printed.items():
        if name == "text":
            continue
        same = answers.equal(answers.expected(solution, name), answers.read(name, text))
        erratum = ex.erratum(name)
        if erratum is None:
            assert same, f"{exercise_id}: the notes print {name} = {text}, the engine disagrees"
        else:
            assert not same, f"{exercise_id}: erratum for {name}, but the printed value is right"
    for erratum in ex.errata:
        assert erratum.field in ex.printed, f"{exercise_id}: erratum for unprinted {erratum.field}"
        assert erratum.field in ex.answer, f"{exercise_id}: erratum {erratum.field} has no answer"


def test_the_errata_found_in_the_notes():
    found = {(e.id, err.field) for e in catalogue.catalogue().values() for err in e.errata}
    assert found == {
        ("box-example-2", "direction"),
        ("box-example-2", "facing"),
        ("reflect-sphere-example-2", "roots"),
        ("reflect-sphere-example-2", "points"),
        ("reflect-sphere-example-2", "start"),
        ("reflect-sphere-example-2", "first"),
        ("reflect-sphere-example-2", "normal_divisor"),
        ("reflect-sphere-example-2", "reflected"),
    }


def test_unknown_exercise_lists_the_known_ones():
    with pytest.raises(
        catalogue.UnknownExercise,
        match="no exercise 'sphere-9'; the catalogue has: plane-example, ",
    ):
        catalogue.get("sphere-9")


ALL_IDS = ", ".join(catalogue.catalogue())


@pytest.mark.parametrize(
    ("typed", "near"),
    [
        ("box-exampel-2", "box-example-2"),  # two letters swapped
        ("box-example2", "box-example-2"),  # a dash left out
        ("plane-exemple", "plane-example"),
        ("Plane-Example", "plane-example"),  # capitals
        ("reflectexercise", "reflect-exercise"),
        ("sphere-exercise-9", "sphere-exercise-i"),
        ("box-example", "box-example-1 or box-example-2"),  # tied: both, in the notes' order
        ("normal-example-3", "normal-example-1 or normal-example-2"),
    ],
)
def test_a_mistyped_id_gets_the_nearest_ids_first_then_the_list(typed, near):
    with pytest.raises(catalogue.UnknownExercise) as err:
        catalogue.get(typed)
    assert str(err.value) == (
        f"no exercise {typed!r}; did you mean {near}? The catalogue has: {ALL_IDS}"
    )


@pytest.mark.parametrize("typed", ["nope", "sphere-9", "plane", "x" * 40, ""])
def test_an_id_near_nothing_gets_only_the_list(typed):
    with pytest.raises(catalogue.UnknownExercise) as err:
        catalogue.get(typed)
    assert str(err.value) == f"no exercise {typed!r}; the catalogue has: {ALL_IDS}"


def test_the_command_line_says_did_you_mean_first():
    from typer.testing import CliRunner

    from solver.cli.app import app

    result = CliRunner().invoke(app, ["exercise", "show", "box-exampel-2"])
    assert result.exit_code == 2
    assert result.output.startswith(
        "raysolve: error: no exercise 'box-exampel-2'; did you mean box-example-2? The catalogue"
    )
    assert result.output.count("\n") == 1
