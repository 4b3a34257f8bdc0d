"""Every hostile input and situation the suite runs, by class (the classes of the hostile-inputs
issue), with the test that runs it: ``(class, case, "tests/...py::test_function")``.

A case is one input or one situation; a parametrised test runs several. The workflow tests
(``tests/workflow/``) run their inputs through Snakemake, beside good drawings that must finish;
the unit tests call the function that meets the input first. ``tests/project/test_bad_input_suite.py``
checks that every test named here exists and that every class has cases.
"""

CLASSES = {
    "paths": "the drawings folder overlapping the workflow's own folders; the user's files stay",
    "metadata": "image metadata past the decoder's limits",
    "lifecycle": "a photo changed, replaced or deleted after a run; nothing stale stays",
    "forged records": "file names that could inject rows into the drawings table",
    "names and files": "names, links and kinds of files the file system allows",
    "questionnaires": "questionnaire exports in other encodings, broken or not CSV",
    "config": "config values that pass the schema and fail later, or fail it",
    "pixels": "alpha channels and pixel formats that mean something else",
    "damaged or unusable": "photos that are damaged, not images, or hold no character",
    "interrupts and messages": "Ctrl-C, kills, repeated names in the summary",
}

BAD = "tests/workflow/test_bad_inputs.py"
LIFE = "tests/workflow/test_lifecycle.py"
CRASH = "tests/workflow/test_crash_and_determinism.py"
DRAW = "tests/unit/workflow/test_drawings.py"
PHOTO = "tests/unit/extraction/test_photo.py"
EXTRACT = "tests/unit/extraction/test_extraction.py"
RESP = "tests/unit/study/test_responses.py"
TABLE = "tests/unit/preview/test_drawings_table.py"
CONF = "tests/unit/workflow/test_config_check.py"

SUITE = [
    # paths
    ("paths", "drawings folder inside results/, holding the user's sprite.png",
     f"{BAD}::test_a_drawings_folder_inside_results_stops_the_run_and_the_users_files_stay"),
    ("paths", "drawings folder = results/, logs/, benchmarks/ or .snakemake/",
     f"{DRAW}::test_a_drawings_folder_overlapping_the_workflows_own_folders_is_refused"),
    ("paths", "a link to the drawings folder placed in results/", f"{DRAW}::test_a_link_into_results_counts_as_results"),
    ("paths", "a drawings folder of its own, inside or outside the checkout", f"{DRAW}::test_a_drawings_folder_of_its_own_is_accepted"),
    # metadata
    ("metadata", "zTXt comment inflating past Pillow's limit", f"{PHOTO}::test_a_text_chunk_that_inflates_past_pillows_limit_is_dropped_and_the_pixels_kept"),
    ("metadata", "compressed XMP (iTXt) past the limit", f"{PHOTO}::test_a_text_chunk_that_inflates_past_pillows_limit_is_dropped_and_the_pixels_kept"),
    ("metadata", "text chunks past Pillow's total text memory", f"{PHOTO}::test_text_beyond_pillows_total_text_memory_is_dropped"),
    ("metadata", "a text chunk with a wrong checksum", f"{PHOTO}::test_a_text_chunk_with_a_wrong_checksum_is_still_damage"),
    ("metadata", "a 3 MB zTXt chunk through the workflow", f"{BAD}::test_oversized_metadata_is_dropped_and_the_drawing_matches_the_plain_one"),
    # lifecycle
    ("lifecycle", "photo replaced by a different image with an older mtime", f"{LIFE}::test_a_photo_replaced_by_an_older_different_file_is_judged_again"),
    ("lifecycle", "accepted photo replaced by an unusable file", f"{LIFE}::test_a_photo_replaced_by_an_unusable_file_leaves_its_refusal_and_nothing_else"),
    ("lifecycle", "photo deleted; another folder's results", f"{LIFE}::test_a_deleted_photos_folder_is_pruned_and_another_folders_results_stay"),
    ("lifecycle", "stale results told apart by drawings folder", f"{DRAW}::test_stale_results_are_those_of_this_folders_deleted_photos_only"),
    ("lifecycle", "a photo added to a finished run", "tests/workflow/test_workflow.py::test_adding_a_photo_processes_only_that_drawing"),
    # forged records
    ("forged records", "tab in a file name", f"{TABLE}::test_a_file_name_with_any_character_cannot_forge_a_row"),
    ("forged records", "newline forging a row", f"{TABLE}::test_a_file_name_with_any_character_cannot_forge_a_row"),
    ("forged records", "carriage return", f"{TABLE}::test_a_file_name_with_any_character_cannot_forge_a_row"),
    ("forged records", "vertical tab, form feed, NEL", f"{TABLE}::test_a_file_name_with_any_character_cannot_forge_a_row"),
    ("forged records", "Unicode line and paragraph separators", f"{TABLE}::test_a_file_name_with_any_character_cannot_forge_a_row"),
    ("forged records", "backslash", f"{TABLE}::test_a_file_name_with_any_character_cannot_forge_a_row"),
    ("forged records", "undecodable bytes (surrogate escapes)", f"{TABLE}::test_a_file_name_with_any_character_cannot_forge_a_row"),
    ("forged records", "a table that is not a drawings table", f"{TABLE}::test_a_file_that_is_not_a_drawings_table_is_an_error_naming_it"),
    # names and files
    ("names and files", "spaces and capitals", f"{BAD}::test_awkward_names_become_safe_names"),
    ("names and files", "accents, upper-case suffix", f"{BAD}::test_awkward_names_become_safe_names"),
    ("names and files", "emoji and text", f"{BAD}::test_awkward_names_become_safe_names"),
    ("names and files", "emoji only", f"{BAD}::test_awkward_names_become_safe_names"),
    ("names and files", "a name like a command-line option", f"{BAD}::test_awkward_names_become_safe_names"),
    ("names and files", "any Unicode text as a name", f"{DRAW}::test_every_name_matches_the_wildcard_pattern"),
    ("names and files", "Unicode forms: decomposed, composed, full-width", f"{DRAW}::test_names_are_made_safe"),
    ("names and files", "names up to 255 bytes", f"{DRAW}::test_every_name_is_short_enough_for_every_path_made_from_it"),
    ("names and files", "long names that differ only at the end", f"{DRAW}::test_long_names_are_cut_and_stay_distinct"),
    ("names and files", "two files mapping to one name", f"{BAD}::test_two_files_with_one_name_stop_the_run_naming_both"),
    ("names and files", "a link outside the drawings folder", f"{BAD}::test_a_link_outside_the_folder_is_skipped_with_a_warning"),
    ("names and files", "a pipe named .png", f"{BAD}::test_entries_that_are_not_photos_are_skipped_with_the_reason"),
    ("names and files", "a folder named .png", f"{BAD}::test_entries_that_are_not_photos_are_skipped_with_the_reason"),
    ("names and files", "a link loop", f"{BAD}::test_entries_that_are_not_photos_are_skipped_with_the_reason"),
    ("names and files", "a .heic photo", f"{BAD}::test_entries_that_are_not_photos_are_skipped_with_the_reason"),
    ("names and files", "a .webp photo", f"{BAD}::test_entries_that_are_not_photos_are_skipped_with_the_reason"),
    ("names and files", "every kind of entry (broken link, socket, hidden file)", f"{DRAW}::test_every_kind_of_entry_is_a_drawing_or_skipped_with_a_reason"),
    # questionnaires
    ("questionnaires", "UTF-8 with a BOM", f"{RESP}::test_an_export_in_any_common_encoding_is_read"),
    ("questionnaires", "UTF-16 LE and BE, with and without a BOM", f"{RESP}::test_an_export_in_any_common_encoding_is_read"),
    ("questionnaires", "Windows-1252", f"{RESP}::test_an_export_in_any_common_encoding_is_read"),
    ("questionnaires", "Excel's UTF-16 and Windows-1252 through the workflow", f"{BAD}::test_questionnaires_in_excel_encodings_are_decoded"),
    ("questionnaires", "a binary file named .csv", f"{RESP}::test_an_export_that_is_not_text_is_one_problem_and_the_others_are_read"),
    ("questionnaires", "an unreadable export", f"{RESP}::test_an_unreadable_export_is_one_problem"),
    ("questionnaires", "non-CSV files and folders in the responses folder", f"{RESP}::test_the_folder_gives_its_csv_files_and_says_why_it_skips_the_rest"),
    ("questionnaires", "a missing column, an unknown answer, an unknown drawing", f"{BAD}::test_bad_questionnaire_rows_are_reported_with_file_and_line"),
    # config
    ("config", "values out of range or of the wrong type (5)", f"{BAD}::test_a_config_value_out_of_range_or_of_the_wrong_type_names_the_key"),
    ("config", "an unknown optimizer", f"{BAD}::test_a_config_value_that_fails_with_another_key_stops_the_run_before_any_job"),
    ("config", "a frame rate that does not divide the step rate", f"{BAD}::test_a_config_value_that_fails_with_another_key_stops_the_run_before_any_job"),
    ("config", "a replay too short for a loop", f"{BAD}::test_a_config_value_that_fails_with_another_key_stops_the_run_before_any_job"),
    ("config", "an optimizer name in another case", f"{CONF}::test_an_optimizer_name_in_any_case_is_the_canonical_one"),
    ("config", "several problems at once", f"{CONF}::test_every_problem_is_listed_at_once"),
    # pixels
    ("pixels", "16-bit, gray, palette, CMYK, gray + alpha (5)", f"{BAD}::test_valid_modes_find_the_same_character"),
    ("pixels", "16-bit values scaled, not clipped", f"{PHOTO}::test_sixteen_bit_values_are_scaled_not_clipped"),
    ("pixels", "an opaque alpha channel", f"{PHOTO}::test_opaque_alpha_is_ignored_and_real_alpha_kept"),
    ("pixels", "palette transparency", f"{PHOTO}::test_a_palette_image_with_a_transparent_index_keeps_its_alpha"),
    ("pixels", "a cut-out whose hidden pixels are black", f"{EXTRACT}::test_an_alpha_channel_that_cuts_out_the_character_is_its_outline"),
    ("pixels", "a page pasted on a transparent canvas", f"{BAD}::test_an_alpha_that_isolates_the_page_is_ignored_and_said_so"),
    ("pixels", "a yellow crayon on a page of any hue", f"{EXTRACT}::test_yellow_crayon_outline_is_found_and_filled"),
    ("pixels", "EXIF orientations", f"{PHOTO}::test_exif_orientation_is_applied"),
    # damaged or unusable
    ("damaged or unusable", "empty, truncated PNG and JPEG, text and HTML named as images, bad checksum (6)", f"{BAD}::test_refused_with_the_file_and_the_reason"),
    ("damaged or unusable", "one pixel, fully transparent, blank, black, noise, handwriting, too small (7)", f"{BAD}::test_refused_with_the_file_and_the_reason"),
    ("damaged or unusable", "30000 x 30000 pixels and a decompression bomb", f"{BAD}::test_huge_images_never_reach_memory"),
    ("damaged or unusable", "304 random mutations of real PNG and JPEG files", "tests/unit/extraction/test_fuzz_photos.py::test_a_mutated_photo_is_accepted_or_refused_for_a_foreseen_reason"),
    ("damaged or unusable", "a character touching every border, two of a size, a limbless blob", f"{BAD}::test_valid_unusual_images_are_accepted_and_finish"),
    # interrupts and messages
    ("interrupts and messages", "Ctrl-C in a stage", "tests/unit/workflow/test_cli_options.py::test_an_interrupted_stage_says_so_in_one_line_and_exits_130"),
    ("interrupts and messages", "a kill at each stage, then a rerun", f"{CRASH}::test_sigkill_then_rerun_gives_the_same_bytes"),
    ("interrupts and messages", "no half-written artifact after a run", f"{BAD}::test_no_temporary_or_half_written_files"),
]
