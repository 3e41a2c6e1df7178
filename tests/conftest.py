"""Shared test setup: the terminal's colour settings never leak into exact-string tests, and
the slow tests are marked ``slow`` so that ``pytest -m "not slow"`` is a quick subset."""

import pytest

#: tests of 0.5 s or more each (all their cases together; measured in one process, idle
#: machine, with ``--durations=0``), marked ``slow`` here in one list rather than one decorator
#: each; tests/test_suite_split.py checks that every name still names a test. The full suite,
#: slow ones included, is what CI runs (see docs/development.md, "The quick subset").
SLOW = (
    "test_adaptive_props.py::test_adaptive_plane_and_box_decisions_equal_exact",
    "test_adaptive_props.py::test_blocked_adaptive_plane_box_reflect_certain_means_exact",
    "test_adaptive_props.py::test_blocked_adaptive_sphere_certain_means_exact",
    "test_audit.py::test_injection_through_every_option",
    "test_bench_quick.py::test_a_run_compared_with_itself_flags_nothing",
    "test_bench_quick.py::test_compare_flags_speed_accuracy_and_missing_rows",
    "test_bench_quick.py::test_compare_on_the_command_line",
    "test_bench_quick.py::test_quick_runs_the_quick_plan_on_every_workload",
    "test_check_forms.py::test_reading_by_parts_is_reading_the_whole",
    "test_cli.py::test_every_command_has_help_with_an_example",
    "test_core_solvers.py::test_core_imports_no_ui_or_numeric_libraries",
    "test_docs.py::test_the_site_builds_strictly",
    "test_docs.py::test_transcripts_are_the_real_output",
    "test_files.py::test_bench_plot_is_written_whole_and_only_with_force",
    "test_files.py::test_force_replaces_the_file_whole",
    "test_fuzz.py::test_near_valid_inputs_parse_or_raise_our_own_error",
    "test_fuzz.py::test_valid_inputs_from_the_grammar_parse",
    "test_generate.py::test_core_and_documents_import_lazily",
    "test_generate.py::test_every_step_in_order_with_its_maths",
    "test_generate.py::test_generate_command",
    "test_generate_plot.py::test_every_exercise_has_a_picture",
    "test_generate_plot.py::test_labels_stay_inside_the_picture",
    "test_generate_plot.py::test_no_two_axes_along_one_line_of_the_screen",
    "test_generate_plot.py::test_save_plot_picks_the_format_and_never_overwrites",
    "test_hostile.py::test_a_batch_of_10000_rows_reports_every_row_it_read",
    "test_hostile_elsewhere.py::test_a_long_batch_is_limited_per_answer_not_as_a_whole",
    "test_hostile_elsewhere.py::test_one_slow_answer_in_a_batch_is_stopped_in_its_row",
    "test_limits.py::test_inner_limit_fires_first_and_the_outer_goes_on",
    "test_limits.py::test_inner_limit_never_extends_the_outer_one",
    "test_limits.py::test_quick_work_is_untouched_and_the_timer_is_disarmed",
    "test_limits.py::test_the_budget_is_cpu_time_so_waiting_does_not_count",
    "test_numeric_compiled.py::test_a_strided_view_is_read_as_columns",
    "test_numeric_compiled.py::test_numba_only_where_the_bench_asks",
    "test_numeric_modes.py::test_bench_command_json_and_table",
    "test_numeric_modes.py::test_plain_solve_never_imports_numpy",
    "test_parse_props.py::test_arbitrary_text_only_raises_raysolve_errors",
    "test_parse_props.py::test_planes_round_trip",
    "test_parse_props.py::test_rays_round_trip",
    "test_parse_props.py::test_spheres_round_trip",
    "test_parse_speed.py::test_coefficients_are_polys_on_many_random_equations",
    "test_plot_once.py::test_the_vectorised_view_is_the_one_by_one_view",
    "test_practice.py::test_no_problem_repeats_within_a_set",
    "test_practice.py::test_same_set_in_a_fresh_interpreter_with_another_hash_seed",
    "test_practice_property.py::test_every_problem_is_solvable_at_its_level",
    "test_prose.py::test_wrapping_keeps_every_word_fits_the_width_and_never_splits_maths",
    "test_question.py::test_every_mode_solves_as_the_matching_command",
    "test_question_errors.py::test_plot_does_what_the_command_does",
    "test_question_hostile.py::test_any_text_is_read_or_refused_with_raysolves_own_error",
    "test_registry.py::test_a_document_embeds_its_picture",
    "test_registry.py::test_a_picture_of_a_reflection_off_it",
    "test_registry.py::test_a_picture_of_it_shows_the_shape_and_every_crossing",
    "test_reliability_files.py::test_sigkill_while_writing_a_document_and_its_figure_leaves_nothing_in_the_way",
    "test_reliability_fuzz.py::test_every_command_ends_cleanly_within_its_budget_whatever_it_is_given",
    "test_reliability_load.py::test_the_same_batch_gets_the_same_marks_with_both_cores_busy",
    "test_reliability_messages.py::test_an_output_path_the_system_refuses_is_one_line",
    "test_rough_edges.py::test_completion_completes_commands_and_options",
    "test_rough_edges.py::test_on_a_terminal_the_long_commands_show_a_bar_on_stderr",
    "test_rough_edges.py::test_piped_long_commands_print_no_progress_bar",
    "test_rough_edges.py::test_render_writes_png_ppm_and_jpeg_by_the_ending",
    "test_scene.py::test_fresnel_off_removes_the_split",
    "test_scene_certified.py::test_a_pixel_certified_matches_its_exact_trace",
    "test_scene_certified.py::test_plain_trace_is_ascii",
    "test_scene_render.py::test_picture_matches_the_stored_reference",
    "test_scene_render.py::test_pixel_derivation_agrees_with_the_pixel",
    "test_scene_render.py::test_plain_solving_does_not_import_numpy",
    "test_scene_render.py::test_render_command_writes_a_png_and_refuses_to_overwrite",
    "test_sentences.py::test_every_sentence_agrees_with_the_facts",
    "test_startup.py::test_commands_that_solve_nothing_import_no_sympy",
    "test_startup.py::test_import_solver_is_cheap_and_names_load_on_first_use",
    "test_startup.py::test_the_probe_sees_sympy_when_a_command_solves",
    "test_startup.py::test_version_and_list_print_what_they_did",
    "test_structure.py::test_core_imports_nothing_but_itself_sympy_the_errors_and_the_records",
    "test_structure.py::test_no_import_circles_in_solver",
    "test_study_kinds.py::test_every_kind_has_every_mode_shaped_as_its_reference",
    "test_working.py::test_a_misprinted_line_is_wrong_for_the_reason_of_its_erratum",
    "test_working.py::test_the_answer_the_working_reaches_is_the_students_own_text",
    "test_working.py::test_the_final_answer_is_marked_exactly_as_check_marks_it",
    "test_working.py::test_the_notes_working_follows_except_where_the_notes_misprint",
    "test_working_cli.py::test_every_solving_command_has_the_option",
    "test_working_html.py::test_each_line_has_its_verdict_and_the_first_wrong_is_marked",
    "test_working_read.py::test_any_jumble_of_the_notes_symbols_gets_a_verdict_never_an_error",
    "test_working_slips.py::test_a_slip_is_the_first_wrong_line_and_its_reason_names_it",
    "test_working_slips.py::test_after_a_slip_later_lines_follow_from_the_students_own_values",
)


def pytest_collection_modifyitems(config, items):
    slow = set(SLOW)
    for item in items:
        if item.nodeid.split("[")[0].removeprefix("tests/") in slow:
            item.add_marker(pytest.mark.slow)


@pytest.fixture(autouse=True)
def _clean_colour_env(monkeypatch):
    for name in ("NO_COLOR", "FORCE_COLOR", "COLUMNS", "TERM"):
        monkeypatch.delenv(name, raising=False)
