# The handloco command as a user meets it: exit codes, messages, outputs.

# cli_fixture_program(VAR PROGRAM TEST): PROGRAM.cpp (fixture_main.hpp) writes CLI inputs into
# the output folder of the test TEST, which sets up the cli_fixtures fixture; VAR names that folder.
function(cli_fixture_program var program test_name)
  add_executable(${program} ${program}.cpp)
  target_link_libraries(${program} PRIVATE handloco::core)
  target_include_directories(${program} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  handloco_warnings(${program})
  handloco_test_output(dir ${test_name})
  add_test(NAME ${test_name} COMMAND ${program} ${dir})
  set_tests_properties(${test_name} PROPERTIES FIXTURES_SETUP cli_fixtures)
  set(${var} ${dir} PARENT_SCOPE)
endfunction()

cli_fixture_program(fixtures make_cli_fixtures cli.make_fixtures)

# cli_case(name EXIT code [STDOUT regex] [STDERR regex] [FILES f...] ARGS args...): the test
# cli.<name> (tests/TestCases.cmake); `<out>` is its own output folder.
function(cli_case name)
  handloco_cli_case(cli.${name} ${ARGN} FIXTURES cli_fixtures)
endfunction()

cli_case(help EXIT 0 STDOUT "replay" ARGS --help)
cli_case(version EXIT 0 STDOUT "handloco 0\\.1" ARGS --version)
cli_case(replay_help EXIT 0 STDOUT "--capture.*--model.*--out.*--hand" ARGS replay --help)
cli_case(no_subcommand EXIT 2 STDERR "subcommand" ARGS)
cli_case(unknown_subcommand EXIT 2 STDERR "frobnicate" ARGS frobnicate)
cli_case(replay_missing_option EXIT 2 STDERR "--capture" ARGS replay --model ${fixtures}/model.json --out <out>/x)
cli_case(replay_bad_hand EXIT 2 STDERR "--hand" ARGS replay --capture ${fixtures}/session.capture.csv
  --model ${fixtures}/model.json --out <out>/x --hand middle)
cli_case(replay_missing_capture EXIT 1 STDERR "no_such\\.capture\\.csv" ARGS replay
  --capture ${fixtures}/no_such.capture.csv --model ${fixtures}/model.json --out <out>/missing)
cli_case(replay_missing_model EXIT 1 STDERR "no_such_model\\.json" ARGS replay
  --capture ${fixtures}/session.capture.csv --model ${fixtures}/no_such_model.json --out <out>/missing)
cli_case(replay_bad_quaternion EXIT 1 STDERR "bad_quaternion\\.capture\\.csv:[0-9]+: .*quaternion" ARGS replay
  --capture ${fixtures}/bad_quaternion.capture.csv --model ${fixtures}/model.json --out <out>/bad)
cli_case(replay_runs EXIT 0 STDOUT "144 frames of the right hand.*operator: [0-9.e+-]+ s arm raised, 0 homes, 0 collisions"
  FILES <out>/ok/trajectory.csv <out>/ok/summary.json
  ARGS replay --capture ${fixtures}/session.capture.csv --model ${fixtures}/model.json --out <out>/ok)
cli_case(replay_left_has_no_frames EXIT 1 STDERR "no frames of the left hand" ARGS replay
  --capture ${fixtures}/session.capture.csv --model ${fixtures}/model.json --out <out>/left --hand left)

# handloco import. Small inputs are written here at configure time; the cases
# on the real sets in ../shared are disabled (ctest: "Not Run (Disabled)")
# when ../shared is absent.
set(import_in ${HANDLOCO_TEST_INPUT_ROOT}/cli_import)
# A made-up 2-D hand (not from ../shared): landmark i at x = (i mod 5) / 10 - 0.2,
# y = -(1 + i / 5) * 0.15, written in hundredths; the last pair is set apart
# so that one file can spoil it.
set(coords "")
foreach(i RANGE 19)
  math(EXPR x "(${i} % 5) * 10 - 20")
  math(EXPR y "0 - (1 + ${i} / 5) * 15")
  string(APPEND coords ",${x}e-2,${y}e-2")
endforeach()
file(WRITE ${import_in}/two_rows.csv "1${coords},0,-60e-2\n2${coords},0,-75e-2\n")
file(WRITE ${import_in}/bad_label.csv "1${coords},0,-60e-2\n77${coords},0,-60e-2\n")
file(WRITE ${import_in}/short_row.csv "1${coords},0,-60e-2\n0${coords},0,-60e-2\n1,0.5,0.5\n")
file(WRITE ${import_in}/bad_number.csv "1${coords},0,-0.6x\n")
cli_case(import_help EXIT 0 STDOUT "IN.*OUT.*--from.*--hand.*--aspect.*--depth-scale.*--derive-orientations"
  ARGS import --help)
cli_case(import_missing_from EXIT 2 STDERR "--from" ARGS import ${import_in}/two_rows.csv <out>/x.capture.csv)
cli_case(import_unknown_format EXIT 2 STDERR "--from" ARGS import --from csv ${import_in}/two_rows.csv <out>/x.capture.csv)
cli_case(import_missing_out EXIT 2 STDERR "OUT" ARGS import --from mediapipe2d ${import_in}/two_rows.csv)
cli_case(import_hand_not_for_handpose EXIT 2 STDERR "--hand applies to the MediaPipe formats only"
  ARGS import --from handpose --hand left ${import_in} <out>/x.capture.csv)
cli_case(import_aspect_not_for_2d EXIT 2 STDERR "--aspect applies to mediapipe-asl only"
  ARGS import --from mediapipe2d --aspect 0.75 ${import_in}/two_rows.csv <out>/x.capture.csv)
cli_case(import_depth_scale_not_for_2d EXIT 2 STDERR "--depth-scale applies to mediapipe-asl only"
  ARGS import --from mediapipe2d --depth-scale 1.5 ${import_in}/two_rows.csv <out>/x.capture.csv)
cli_case(import_out_is_in EXIT 2 STDERR "OUT is the input file"
  ARGS import --from mediapipe2d ${import_in}/two_rows.csv ${import_in}/two_rows.csv)
cli_case(import_missing_input EXIT 1 STDERR "no_such\\.csv: file does not exist"
  ARGS import --from mediapipe2d ${import_in}/no_such.csv <out>/x.capture.csv)
cli_case(import_bad_label EXIT 1 STDERR "bad_label\\.csv:2: field 1 \\(label\\): `77` is not a label"
  ARGS import --from mediapipe2d ${import_in}/bad_label.csv <out>/bad.capture.csv)
cli_case(import_short_row EXIT 1 STDERR "short_row\\.csv:3: row has 3 fields, expected 43"
  ARGS import --from mediapipe2d ${import_in}/short_row.csv <out>/bad.capture.csv)
cli_case(import_bad_number EXIT 1 STDERR "bad_number\\.csv:1: field 43 \\(y20\\): `-0\\.6x` is not a finite number"
  ARGS import --from mediapipe2d ${import_in}/bad_number.csv <out>/bad.capture.csv)
cli_case(import_wrong_format_header EXIT 1 STDERR "two_rows\\.csv:1: header field 1 is `1`, expected `label`"
  ARGS import --from mediapipe-asl ${import_in}/two_rows.csv <out>/bad.capture.csv)
cli_case(import_two_rows EXIT 0 STDOUT "import: 2 rows \\(fist 1, pointing 1\\)"
  FILES <out>/two.capture.csv
  ARGS import --from mediapipe2d ${import_in}/two_rows.csv <out>/two.capture.csv)
# --derive-orientations: the pose model, which refuses a positions-only capture
# (cli.eval_positions_only), reads every frame of the derived one.
cli_case(import_derive_orientations EXIT 0 STDOUT "import: 2 rows .*orientations derived from positions"
  FILES <out>/two.capture.csv
  ARGS import --from mediapipe2d --derive-orientations ${import_in}/two_rows.csv <out>/two.capture.csv)
handloco_test_output(derived cli.import_derive_orientations)
cli_case(eval_pose_model_on_derived EXIT 0 STDOUT "feature set paper168\\) on 2 frames .*0 unusable"
  ARGS eval --model ${PROJECT_SOURCE_DIR}/assets/models/gesture-pose.json --data ${derived}/two.capture.csv)
set_tests_properties(cli.import_derive_orientations PROPERTIES FIXTURES_SETUP cli_derived)
set_tests_properties(cli.eval_pose_model_on_derived PROPERTIES FIXTURES_REQUIRED cli_derived)

set(hands_dir ${HANDLOCO_SHARED_DIR}/data/hands)
# Counts per class, counted independently of the importer (awk; see tests/core/test_import_mediapipe.cpp).
cli_case(import_real_kazuhito EXIT 0 STDOUT "import: 4450 rows \\(fist 1572, pointing 1356, unknown 1522\\)"
  ARGS import --from mediapipe2d ${hands_dir}/mediapipe_kazuhito00/keypoint.csv <out>/kazuhito.capture.csv)
cli_case(import_real_asl EXIT 0
  STDOUT "import: 10508 rows \\(excluded 2028, fist 2015, pointing 807, unknown 5658\\)"
  ARGS import --from mediapipe-asl ${hands_dir}/mediapipe_asl_graudt/asl_landmarks_all.csv <out>/asl.capture.csv)
cli_case(import_real_handpose EXIT 0 STDOUT "import: 14 rows \\(fist 2, pointing 2, unknown 10\\)"
  ARGS import --from handpose ${hands_dir}/quest_handywork <out>/handpose.capture.csv)
cli_case(import_real_webxr_csv EXIT 0 STDOUT "import: 14 rows \\(fist 2, pointing 2, unknown 10\\)"
  ARGS import --from webxr-csv ${hands_dir}/quest_handywork/handywork_poses_joints.csv <out>/webxr.capture.csv)
foreach(name kazuhito asl handpose webxr_csv)
  if(NOT EXISTS ${hands_dir})
    set_tests_properties(cli.import_real_${name} PROPERTIES DISABLED TRUE)
  endif()
endforeach()

# ---- train / eval (fixtures: noisy stick hands from make_cli_fixtures)
handloco_test_output(trained cli.train_runs)
cli_case(train_help EXIT 0
  STDOUT "--data.*--out.*--feature-set.*--hidden.*--epochs.*--batch.*--lr.*--beta1.*--beta2.*--patience.*--val-fraction.*--seed.*--init.*--history"
  ARGS train --help)
cli_case(eval_help EXIT 0 STDOUT "--model.*--data.*--json.*--confusion-png.*--reliability-png.*--enter-probability"
  ARGS eval --help)
cli_case(train_runs EXIT 0
  STDOUT "180 frames \\(fist 60, pointing 60, unknown 60\\); skipped: 4 excluded, 3 unlabelled, 2 unusable \\(hand inactive 2\\).*epoch +1/40  train loss [0-9.]+ acc .* val loss .*train: kept epoch [0-9]+ of [0-9]+"
  FILES ${trained}/model.json ${trained}/model.history/history.csv ${trained}/model.history/history.png
    ${trained}/model.history/validation-confusion.png
  ARGS train --data ${fixtures}/train.capture.csv --out ${trained}/model.json --epochs 40 --seed 3)
# The same command again: the model file must be byte-identical.
cli_case(train_again EXIT 0 FILES <out>/history/history.csv
  ARGS train --data ${fixtures}/train.capture.csv --out <out>/model.json --epochs 40 --seed 3
    --history <out>/history)
handloco_test_output(trained_again cli.train_again)
set_tests_properties(cli.train_runs cli.train_again PROPERTIES FIXTURES_SETUP cli_trained)
add_test(NAME cli.train_is_deterministic
  COMMAND ${CMAKE_COMMAND} -E compare_files ${trained}/model.json ${trained_again}/model.json)
set_tests_properties(cli.train_is_deterministic PROPERTIES FIXTURES_REQUIRED cli_trained)
cli_case(train_fine_tunes EXIT 0 STDOUT "fine-tuning .*model\\.json.*kept epoch"
  FILES <out>/tuned/model.json
  ARGS train --data ${fixtures}/heldout.capture.csv --init ${fixtures}/model.json --out <out>/tuned/model.json --epochs 3)
cli_case(train_init_other_layers EXIT 1 STDERR "model\\.json: the model's hidden layers are 2"
  ARGS train --data ${fixtures}/train.capture.csv --init ${fixtures}/model.json --hidden 128,64 --out <out>/x/model.json)
cli_case(train_init_other_classes EXIT 1 STDERR "model\\.json: the model's classes are fist,pointing,unknown"
  ARGS train --data ${fixtures}/train.capture.csv --init ${fixtures}/model.json --classes fist,other --out <out>/x/model.json)
cli_case(train_init_other_feature_set EXIT 1 STDERR "model\\.json: the model's feature set is 'paper168'"
  ARGS train --data ${fixtures}/train.capture.csv --init ${fixtures}/model.json --feature-set position --out <out>/x/model.json)
cli_case(train_bad_fraction EXIT 2 STDERR "validation fraction"
  ARGS train --data ${fixtures}/train.capture.csv --out <out>/x/model.json --val-fraction 1.5)
cli_case(train_bad_epochs EXIT 2 STDERR "--epochs"
  ARGS train --data ${fixtures}/train.capture.csv --out <out>/x/model.json --epochs many)
cli_case(train_unknown_feature_set EXIT 2 STDERR "--feature-set 'hands'"
  ARGS train --data ${fixtures}/train.capture.csv --out <out>/x/model.json --feature-set hands)
cli_case(train_missing_data EXIT 2 STDERR "--data" ARGS train --out <out>/x/model.json)
cli_case(train_positions_only EXIT 1 STDERR "positions_only\\.capture\\.csv: .*needs orientations"
  ARGS train --data ${fixtures}/positions_only.capture.csv --out <out>/x/model.json)
cli_case(train_unknown_label EXIT 1 STDERR "unknown_label\\.capture\\.csv:[0-9]+: label 'wave'"
  ARGS train --data ${fixtures}/unknown_label.capture.csv --out <out>/x/model.json)

# eval --json: exactly one JSON object on stdout (nlohmann sorts its keys). Keep brackets in
# these patterns balanced: CMake does not split a list inside unbalanced [ ].
cli_case(eval_json EXIT 0
  STDOUT "^\\{\"accuracy\":[0-9.e-]+,\"calibration\":\\{\"bins\":\\[.*\\],\"ece\":[0-9.e-]+,\"frames\":90,\"mce\":[0-9.e-]+\\},\"classes\":\\[\"fist\",\"pointing\",\"unknown\"\\],\"confusion\":\\[\\[[0-9,]+\\],\\[[0-9,]+\\],\\[[0-9,]+\\]\\],\"excluded\":0,.*\"frames\":90,.*\"per_class\":\\{\"fist\":\\{\"f1\":[0-9.e-]+,\"precision\":[0-9.e-]+,\"recall\":[0-9.e-]+,\"support\":30\\}.*\\} *$"
  ARGS eval --model ${fixtures}/model.json --data ${fixtures}/heldout.capture.csv --json)
# The operating point: the filter's default enter probability (0.9) unless told; the 30 unknown
# frames are the still ones. A probability outside (0, 1] is a usage error.
cli_case(eval_operating_point EXIT 0
  STDOUT "\"operating_point\":\\{\"enter_probability\":0\\.9,\"false_motion_rate\":[0-9.e-]+,\"false_motions\":[0-9]+,.*\"motion_frames\":60,.*\"still_frames\":30,\"wrong_motions\":[0-9]+\\}"
  ARGS eval --model ${fixtures}/model.json --data ${fixtures}/heldout.capture.csv --json)
cli_case(eval_enter_probability EXIT 0 STDOUT "\"operating_point\":\\{\"enter_probability\":0\\.5,"
  ARGS eval --model ${fixtures}/model.json --data ${fixtures}/heldout.capture.csv --json --enter-probability 0.5)
# The safeguard: the default config's interlock unless told; the MLP's own figures under "mlp".
cli_case(eval_safeguard_json EXIT 0
  STDOUT "\"mlp\":\\{\"accuracy\":[0-9.e-]+,\"calibration\":\\{.*\"operating_point\":\\{\"enter_probability\":0\\.9,.*\"safeguard\":\"interlock\",\"safeguard_vetoes\":\\{\"frames\":[0-9]+,\"still_frames\":[0-9]+\\}"
  ARGS eval --model ${fixtures}/model.json --data ${fixtures}/heldout.capture.csv --json)
cli_case(eval_safeguard_text EXIT 0
  STDOUT "safeguard: interlock \\(the figures above\\): it turned the MLP's motion into unknown on [0-9]+ frames.*the MLP alone: accuracy [0-9.]+ %. at 0\\.9: false motions [0-9]+ of 30"
  ARGS eval --model ${fixtures}/model.json --data ${fixtures}/heldout.capture.csv)
cli_case(eval_safeguard_none EXIT 0 STDOUT "\"safeguard\":\"none\""
  ARGS eval --model ${fixtures}/model.json --data ${fixtures}/heldout.capture.csv --json --safeguard none)
file(WRITE ${HANDLOCO_TEST_INPUT_ROOT}/cli_eval/no-interlock.json "{\"interlock\": {\"enabled\": false}}\n")
file(WRITE ${HANDLOCO_TEST_INPUT_ROOT}/cli_eval/bad-interlock.json "{\n  \"interlock\": {\n    \"fist_min_flexion_deg\": 400\n  }\n}\n")
cli_case(eval_config_without_interlock EXIT 0 STDOUT "safeguard: none"
  ARGS eval --model ${fixtures}/model.json --data ${fixtures}/heldout.capture.csv
    --config ${HANDLOCO_TEST_INPUT_ROOT}/cli_eval/no-interlock.json)
cli_case(config_bad_interlock EXIT 1
  STDERR "bad-interlock\.json:3: interlock\.fist_min_flexion_deg: must be >= 0 and <= 360, got 400"
  ARGS config --check ${HANDLOCO_TEST_INPUT_ROOT}/cli_eval/bad-interlock.json)
# The interlock's dwell (how long the fingers must show a motion) is a time: not negative.
file(WRITE ${HANDLOCO_TEST_INPUT_ROOT}/cli_eval/bad-interlock-dwell.json "{\"interlock\": {\"dwell_ms\": -5}}\n")
cli_case(config_bad_interlock_dwell EXIT 1
  STDERR "bad-interlock-dwell\.json:1: interlock\.dwell_ms: must be >= 0 and <= 10000, got -5"
  ARGS config --check ${HANDLOCO_TEST_INPUT_ROOT}/cli_eval/bad-interlock-dwell.json)
cli_case(eval_ood_gate EXIT 0 STDOUT "safeguard: ood-gate \\(the figures above\\).*the MLP alone: accuracy"
  ARGS eval --model ${fixtures}/model.json --data ${fixtures}/heldout.capture.csv --safeguard ood-gate
    --ood-reference ${fixtures}/train.capture.csv)
cli_case(eval_ood_gate_needs_reference EXIT 1 STDERR "--safeguard ood-gate needs --ood-reference"
  ARGS eval --model ${fixtures}/model.json --data ${fixtures}/heldout.capture.csv --safeguard ood-gate)
cli_case(eval_ood_reference_without_gate EXIT 1 STDERR "--ood-reference is for --safeguard ood-gate only"
  ARGS eval --model ${fixtures}/model.json --data ${fixtures}/heldout.capture.csv
    --ood-reference ${fixtures}/train.capture.csv)
cli_case(eval_bad_safeguard EXIT 2 STDERR "--safeguard"
  ARGS eval --model ${fixtures}/model.json --data ${fixtures}/heldout.capture.csv --safeguard vibes)
cli_case(eval_safeguard_needs_motion_classes EXIT 1 STDERR "--safeguard interlock needs a model with fist, pointing and unknown"
  ARGS eval --model ${fixtures}/other_classes_model.json --data ${fixtures}/other_classes.capture.csv
    --safeguard interlock)
cli_case(eval_other_classes EXIT 0
  STDOUT "accuracy.*no operating point: the model has no fist and pointing classes.*calibration"
  ARGS eval --model ${fixtures}/other_classes_model.json --data ${fixtures}/other_classes.capture.csv)
cli_case(eval_enter_probability_zero EXIT 2 STDERR "--enter-probability"
  ARGS eval --model ${fixtures}/model.json --data ${fixtures}/heldout.capture.csv --enter-probability 0)
cli_case(eval_enter_probability_above_one EXIT 2 STDERR "--enter-probability"
  ARGS eval --model ${fixtures}/model.json --data ${fixtures}/heldout.capture.csv --enter-probability 1.5)
cli_case(eval_trained EXIT 0
  STDOUT "180 frames .*4 excluded.*precision +recall +f1 +support.*macro avg.*weighted avg.*accuracy.*rows: true class, columns: predicted.*at the filter's enter probability 0\\.90.*false motions [0-9]+ of 60 still frames.*calibration \\(top-class confidence, 10 bins\\): ECE [0-9.]+.*wrote .*confusion\\.png.*wrote .*reliability\\.png"
  FILES <out>/eval/confusion.png <out>/eval/reliability.png
  ARGS eval --model ${trained}/model.json --data ${fixtures}/train.capture.csv --confusion-png <out>/eval/confusion.png
    --reliability-png <out>/eval/reliability.png)
set_tests_properties(cli.eval_trained PROPERTIES FIXTURES_REQUIRED "cli_fixtures;cli_trained")
cli_case(eval_positions_only EXIT 1 STDERR "positions_only\\.capture\\.csv: .*needs orientations"
  ARGS eval --model ${fixtures}/model.json --data ${fixtures}/positions_only.capture.csv)
cli_case(eval_unknown_label EXIT 1 STDERR "unknown_label\\.capture\\.csv:[0-9]+: label 'wave'"
  ARGS eval --model ${fixtures}/model.json --data ${fixtures}/unknown_label.capture.csv)
cli_case(eval_missing_model EXIT 1 STDERR "no_such_model\\.json"
  ARGS eval --model ${fixtures}/no_such_model.json --data ${fixtures}/heldout.capture.csv)
cli_case(eval_missing_data EXIT 1 STDERR "no_such\\.capture\\.csv"
  ARGS eval --model ${fixtures}/model.json --data ${fixtures}/no_such.capture.csv)

# Stable gestures and comfort (issue 4): handloco config, replay --config / --hand either / stage flags.
cli_fixture_program(comfort make_comfort_fixtures cli.make_comfort_fixtures)
cli_case(config_help EXIT 0 STDOUT "--print-defaults.*--check" ARGS config --help)
cli_case(config_needs_a_flag EXIT 2 STDERR "--print-defaults or --check" ARGS config)
cli_case(config_print_defaults EXIT 0 STDOUT "handloco-config/1.*gesture_filter.*smoothing.*locomotion.*comfort.*vignette"
  ARGS config --print-defaults)
cli_case(config_check_ok EXIT 0 STDOUT "\"max_linear_speed_mps\": 0\\.5" ARGS config --check ${comfort}/slow.json)
cli_case(config_check_unknown_key EXIT 1 STDERR "bad_key\\.json:3: comfort\\.max_speed: unknown key"
  ARGS config --check ${comfort}/bad_key.json)
cli_case(config_check_out_of_range EXIT 1 STDERR "out_of_range\\.json:3: gesture_filter\\.dwell_ms: must be >= 0"
  ARGS config --check ${comfort}/out_of_range.json)
cli_case(config_check_missing EXIT 1 STDERR "no_such\\.json: config file not found" ARGS config --check ${comfort}/no_such.json)
cli_case(replay_help_stages EXIT 0 STDOUT "--config.*--hand.*either.*--rotation-axes.*--fist-mode.*--no-filter.*--no-smoothing.*--no-comfort"
  ARGS replay --help)
cli_case(replay_with_config EXIT 0 STDOUT "frames of the right hand" FILES <out>/config/summary.json
  ARGS replay --capture ${fixtures}/session.capture.csv --model ${fixtures}/model.json --out <out>/config
  --config ${comfort}/slow.json)
cli_case(replay_bad_config EXIT 1 STDERR "bad_key\\.json:3: comfort\\.max_speed" ARGS replay
  --capture ${fixtures}/session.capture.csv --model ${fixtures}/model.json --out <out>/bad_config
  --config ${comfort}/bad_key.json)
cli_case(replay_either EXIT 0 STDOUT "144 frames of either hand" FILES <out>/either/summary.json
  ARGS replay --capture ${comfort}/two_hands.capture.csv --model ${fixtures}/model.json --out <out>/either --hand either)
cli_case(replay_bad_hand_choice EXIT 2 STDERR "--hand" ARGS replay --capture ${comfort}/two_hands.capture.csv
  --model ${fixtures}/model.json --out <out>/x --hand both)
cli_case(replay_sequences EXIT 0 STDOUT "frames of the right hand" FILES <out>/sequences/summary.json
  ARGS replay --capture ${comfort}/sequences.capture.csv --model ${fixtures}/model.json --out <out>/sequences
  --config ${comfort}/hand_built.json)
cli_case(replay_sequences_bare EXIT 0 STDOUT "frames of the right hand" FILES <out>/sequences_bare/summary.json
  ARGS replay --capture ${comfort}/sequences.capture.csv --model ${fixtures}/model.json --out <out>/sequences_bare
  --no-filter --no-smoothing --no-comfort)
cli_case(replay_yaw_world EXIT 0 STDOUT "frames of the right hand" FILES <out>/yaw/summary.json
  ARGS replay --capture ${comfort}/dropout.capture.csv --model ${fixtures}/model.json --out <out>/yaw
  --rotation-axes yaw --direction world)
# Grab the world (issue 14, item 4): the bundled demo with fist_mode translate_yaw. Its fists
# barely yaw (the largest turn of one, onset to any later frame of it, is 6.3 deg; with translate
# it is 0): at least 1 deg.
cli_case(replay_fist_mode_translate_yaw EXIT 0
  STDOUT "1350 frames of the right hand.*fist mode translate_yaw: the largest turn of one fist was [1-9][0-9.]* deg"
  FILES <out>/grab/trajectory.csv <out>/grab/summary.json
  ARGS replay --capture ${PROJECT_SOURCE_DIR}/assets/captures/demo.capture.csv
       --model ${PROJECT_SOURCE_DIR}/assets/models/gesture-pose.json --out <out>/grab --fist-mode translate_yaw)
cli_case(replay_bad_fist_mode EXIT 2 STDERR "--fist-mode" ARGS replay --capture ${fixtures}/session.capture.csv
  --model ${fixtures}/model.json --out <out>/x --fist-mode spin)
cli_case(config_check_bad_fist_mode EXIT 1
  STDERR "bad_fist_mode\\.json:3: locomotion\\.fist_mode: must be one of \"translate\", \"translate_yaw\""
  ARGS config --check ${comfort}/bad_fist_mode.json)
# A positions-only source trains and evaluates under a feature set that needs no orientations.
cli_case(train_position_set_on_positions_only EXIT 0 STDOUT "feature set position.*kept epoch"
  FILES <out>/model.json
  ARGS train --data ${fixtures}/positions_only.capture.csv --feature-set position --out <out>/model.json --epochs 5)
handloco_test_output(position_model cli.train_position_set_on_positions_only)
cli_case(eval_position_model EXIT 0 STDOUT "feature set position.*accuracy"
  ARGS eval --model ${position_model}/model.json --data ${fixtures}/positions_only.capture.csv)
set_tests_properties(cli.train_position_set_on_positions_only PROPERTIES FIXTURES_SETUP cli_position_model)
set_tests_properties(cli.eval_position_model PROPERTIES FIXTURES_REQUIRED "cli_fixtures;cli_position_model")
cli_case(tune_filter_help EXIT 0 STDOUT "--capture.*--model.*--config.*--hand.*--out" ARGS tune-filter --help)
cli_case(tune_filter_runs EXIT 0 STDOUT "raw argmax:.*configured:.*settings meet the targets.*best:" FILES <out>/trials.csv
  ARGS tune-filter --capture ${comfort}/sequences.capture.csv --model ${fixtures}/model.json --out <out>/trials.csv)
cli_case(tune_filter_no_frames EXIT 1 STDERR "no frames of the left hand"
  ARGS tune-filter --capture ${comfort}/sequences.capture.csv --model ${fixtures}/model.json --hand left)

# handloco synth: frames, sequences with events, and its errors.
cli_case(synth_help EXIT 0 STDOUT "--frames.*--sequence.*--demo.*hard negative" ARGS synth --help)
cli_case(synth_frames EXIT 0 STDOUT "synth: 400 rows \\(excluded [0-9]+, fist [0-9]+, pointing [0-9]+, unknown [0-9]+\\)"
  FILES <out>/synth-frames.capture.csv ARGS synth --frames 200 --seed 3 --out <out>/synth-frames.capture.csv)
cli_case(synth_sequence_events EXIT 0 STDOUT "synth: .*rows"
  FILES <out>/synth-seq.capture.csv <out>/synth-seq.events.csv
  ARGS synth --sequence 5 --seed 4 --rate 72 --events <out>/synth-seq.events.csv --out <out>/synth-seq.capture.csv)
cli_case(synth_needs_one_kind EXIT 2 STDERR "--frames|--sequence|--demo" ARGS synth --out <out>/synth-none.csv)
cli_case(synth_depth_noise_out_of_range EXIT 2 STDERR "--depth-noise" ARGS synth --frames 10 --depth-noise 0.5 --out <out>/synth-depth.csv)
cli_case(synth_depth_compression_out_of_range EXIT 2 STDERR "--depth-compression"
  ARGS synth --frames 10 --depth-compression 1 --out <out>/synth-depth.csv)
cli_case(synth_depth_noise EXIT 0 STDOUT "synth: 20 rows" FILES <out>/synth-depth.csv
  ARGS synth --frames 10 --depth-noise 0.01 --out <out>/synth-depth.csv)
# --derive-orientations (derive_as_position_only, tests/core/test_derived_orientations.cpp):
# the pose model reads every frame of it (the derived orientations are valid)
cli_case(synth_derive_orientations EXIT 0 STDOUT "synth: 40 rows .* \\(orientations, palm and metacarpals derived" FILES <out>/synth-derived.csv
  ARGS synth --frames 20 --depth-noise 0.01 --depth-compression 0.5 --derive-orientations --out <out>/synth-derived.csv)
handloco_test_output(synth_derived cli.synth_derive_orientations)
set_tests_properties(cli.synth_derive_orientations PROPERTIES FIXTURES_SETUP cli_synth_derived)
cli_case(eval_reads_derived_synth EXIT 0 STDOUT "feature set paper168\\) on [0-9]+ frames .*0 unlabelled, 0 unusable"
  ARGS eval --model ${PROJECT_SOURCE_DIR}/assets/models/gesture-pose.json --data ${synth_derived}/synth-derived.csv)
set_tests_properties(cli.eval_reads_derived_synth PROPERTIES FIXTURES_REQUIRED cli_synth_derived)
# --proportions: wider bone proportions (the position model's uneven points); not for the demo's reference hand.
cli_case(synth_proportions EXIT 0 STDOUT "synth: 20 rows" FILES <out>/synth-proportions.csv
  ARGS synth --frames 10 --proportions 0.1 --families pointing-uneven --out <out>/synth-proportions.csv)
cli_case(synth_proportions_out_of_range EXIT 2 STDERR "--proportions"
  ARGS synth --frames 10 --proportions 0.5 --out <out>/synth-proportions-bad.csv)
cli_case(synth_proportions_not_for_the_demo EXIT 2 STDERR "--proportions.*reference hand"
  ARGS synth --demo --proportions 0.1 --out <out>/synth-proportions-demo.csv)
cli_case(synth_two_kinds EXIT 2 STDERR "excludes" ARGS synth --frames 10 --demo --out <out>/synth-two.csv)
cli_case(synth_unknown_family EXIT 2 STDERR "juggling" ARGS synth --frames 10 --families juggling --out <out>/synth-f.csv)
cli_case(synth_bad_rate EXIT 2 STDERR "--rate" ARGS synth --frames 10 --rate -5 --out <out>/synth-r.csv)

# replay --plot, on the fixture session and on the bundled demo with the shipped model (the demo's job).
cli_case(replay_plot EXIT 0 STDOUT "plot -> .*trajectory\\.png" FILES <out>/plot/trajectory.png
  ARGS replay --capture ${fixtures}/session.capture.csv --model ${fixtures}/model.json --out <out>/plot --plot)
set(assets ${PROJECT_SOURCE_DIR}/assets)
cli_case(demo_with_shipped_model EXIT 0
  STDOUT "1350 frames of the right hand.*plot -> .*trajectory\\.png"
  FILES <out>/demo/trajectory.csv <out>/demo/summary.json <out>/demo/trajectory.png
  ARGS replay --capture ${assets}/captures/demo.capture.csv --events ${assets}/captures/demo.events.csv
       --model ${assets}/models/gesture-pose.json --out <out>/demo --plot)
# The shipped models on data they never saw: a held-out synthetic set (another seed than scripts/train-models uses).
cli_case(synth_heldout EXIT 0 FILES <out>/heldout.capture.csv ARGS synth --frames 1500 --seed 7777 --out <out>/heldout.capture.csv)
set_tests_properties(cli.synth_heldout PROPERTIES FIXTURES_SETUP cli_heldout)
handloco_test_output(heldout cli.synth_heldout)
foreach(model pose position)
  cli_case(shipped_${model}_model_on_heldout EXIT 0 STDOUT "accuracy +(1\\.0000|0\\.99[5-9][0-9])"
    ARGS eval --model ${assets}/models/gesture-${model}.json --data ${heldout}/heldout.capture.csv)
  set_tests_properties(cli.shipped_${model}_model_on_heldout PROPERTIES FIXTURES_REQUIRED "cli_fixtures;cli_heldout")
endforeach()

# handloco label: the synthesizer's label rule on a capture's joints (docs/synthesizer.md, "The label rule").
# A noise-free synthesized capture relabelled from its joints: its clear rows keep the synthesizer's
# labels (3887 of 3892 on this seed; the other 5 become excluded, none the other motion class), and
# eval reads the result, skipping the excluded rows.
cli_case(label_help EXIT 0 STDOUT "--capture.*--out.*--hand.*--salvage" ARGS label --help)
cli_case(label_synth_input EXIT 0 FILES <out>/synth.capture.csv
  ARGS synth --frames 2000 --seed 41 --no-noise --out <out>/synth.capture.csv)
set_tests_properties(cli.label_synth_input PROPERTIES FIXTURES_SETUP cli_label_input)
handloco_test_output(label_input cli.label_synth_input)
cli_case(label_synthesized EXIT 0
  STDOUT "label: 4000 rows \\(fist [0-9]+, pointing [0-9]+, unknown [0-9]+, excluded [0-9]+\\) -> .*excluded: [0-9]+ ambiguous, 0 joints not measurable, 0 hand inactive.*the input's labels: [0-9]+ of [0-9]+ rows with a class agree \\((99\\.[5-9][0-9]|100\\.00) %\\), 0 fist/pointing swapped"
  FILES <out>/labelled.capture.csv
  ARGS label --capture ${label_input}/synth.capture.csv --out <out>/labelled.capture.csv)
handloco_test_output(labelled cli.label_synthesized)
cli_case(label_one_hand EXIT 0 STDOUT "label: 4000 rows \\(.*unlabelled 2000 \\(the other hand\\)\\)"
  FILES <out>/left.capture.csv
  ARGS label --capture ${label_input}/synth.capture.csv --out <out>/left.capture.csv --hand left)
cli_case(eval_reads_rule_labels EXIT 0 STDOUT "on [0-9]+ frames .*skipped: [0-9]+ excluded, 0 unlabelled, 0 unusable"
  ARGS eval --model ${assets}/models/gesture-pose.json --data ${labelled}/labelled.capture.csv)
set_tests_properties(cli.label_synthesized cli.label_one_hand PROPERTIES
  FIXTURES_REQUIRED "cli_fixtures;cli_label_input")
set_tests_properties(cli.label_synthesized PROPERTIES FIXTURES_SETUP cli_labelled)
set_tests_properties(cli.eval_reads_rule_labels PROPERTIES FIXTURES_REQUIRED "cli_fixtures;cli_labelled")
cli_case(label_bad_file EXIT 1 STDERR "bad_quaternion\\.capture\\.csv:[0-9]+: .*quaternion"
  ABSENT <out>/bad.capture.csv <out>/bad.capture.csv.partial
  ARGS label --capture ${fixtures}/bad_quaternion.capture.csv --out <out>/bad.capture.csv)
cli_case(label_missing_file EXIT 1 STDERR "no_such\\.capture\\.csv" ABSENT <out>/x.capture.csv
  ARGS label --capture ${fixtures}/no_such.capture.csv --out <out>/x.capture.csv)
cli_case(label_bad_hand EXIT 2 STDERR "--hand"
  ARGS label --capture ${fixtures}/session.capture.csv --out <out>/x.capture.csv --hand middle)
cli_case(label_out_is_in EXIT 2 STDERR "--out is the input file"
  ARGS label --capture ${import_in}/two_rows.csv --out ${import_in}/two_rows.csv)
# The real Quest poses: all but the left shaka (ambiguous by the rule: tests/core/test_measured_hand.cpp).
cli_case(label_real_quest EXIT 0 STDOUT "label: 14 rows \\(fist 2, pointing 2, unknown 9, excluded 1\\).*13 of 14 rows with a class agree"
  ARGS label --capture ${hands_dir}/quest_handywork/poses.capture.csv --out <out>/quest.capture.csv)
if(NOT EXISTS ${hands_dir})
  set_tests_properties(cli.label_real_quest PROPERTIES DISABLED TRUE)
endif()

# A recording cut short (killed mid-line): an error by default, --salvage keeps every complete row.
handloco_test_output(cut cli.make_cut_capture)
add_test(NAME cli.make_cut_capture COMMAND ${CMAKE_COMMAND} -DIN=${fixtures}/session.capture.csv
  -DOUT=${cut}/cut.capture.csv -P ${CMAKE_CURRENT_SOURCE_DIR}/CutLastLine.cmake)
set_tests_properties(cli.make_cut_capture PROPERTIES FIXTURES_REQUIRED cli_fixtures FIXTURES_SETUP cut_capture)
cli_case(replay_cut_short EXIT 1 STDERR "cut\\.capture\\.csv:[0-9]+: the last line has no line end.*--salvage"
  ARGS replay --capture ${cut}/cut.capture.csv --model ${fixtures}/model.json --out <out>/cut_default)
cli_case(replay_salvage EXIT 0 STDOUT "143 frames of the right hand.*--salvage dropped the cut-short last line"
  FILES <out>/cut_salvage/trajectory.csv <out>/cut_salvage/summary.json
  ARGS replay --capture ${cut}/cut.capture.csv --model ${fixtures}/model.json --out <out>/cut_salvage --salvage)
cli_case(eval_salvage EXIT 0 STDOUT "salvage dropped 1 cut-short last line"
  ARGS eval --model ${fixtures}/model.json --data ${cut}/cut.capture.csv --salvage)
cli_case(train_cut_short EXIT 1 STDERR "the last line has no line end"
  ARGS train --data ${cut}/cut.capture.csv --out <out>/cut_model.json --epochs 1)
foreach(case replay_cut_short replay_salvage eval_salvage train_cut_short)
  set_tests_properties(cli.${case} PROPERTIES FIXTURES_REQUIRED "cli_fixtures;cut_capture")
endforeach()

# replay --cloud: collision with a map (issue 14, item 1). The map is read by render/'s loader.
set(demo_args --capture ${assets}/captures/demo.capture.csv --model ${assets}/models/gesture-pose.json)

# replay --robot FILE (issue 32; docs/robot.md): a robot driving down the warehouse aisle at
# 0.15 m/s, heading -Z, sampled each second for 20 s of the demo's 30: each frame records the
# latest sample, and the last 10 s see it stale (robot.stale_ms 500). A bad file is an error
# naming its line, and nothing is written.
set(robot_in ${HANDLOCO_TEST_INPUT_ROOT}/cli_robot)
set(robot_rows "# a robot driving down the aisle (tests/cli/CMakeLists.txt)\nt_s,x,y,z,qx,qy,qz,qw\n")
foreach(k RANGE 0 20)
  math(EXPR z_mm "1000 + 150 * ${k}")
  math(EXPR z_m "${z_mm} / 1000")
  math(EXPR z_frac "${z_mm} % 1000")
  string(LENGTH "${z_frac}" digits)
  if(digits EQUAL 1)
    set(z_frac "00${z_frac}")
  elseif(digits EQUAL 2)
    set(z_frac "0${z_frac}")
  endif()
  string(APPEND robot_rows "${k},0,0,-${z_m}.${z_frac},0,0.7071068,0,0.7071068\n")
endforeach()
file(WRITE ${robot_in}/aisle-robot.csv "${robot_rows}")
file(WRITE ${robot_in}/bad-robot.csv "t_s,x,y,z,qx,qy,qz,qw\n0,0,0,-1,0,0.7071068,0,0.7071068\n1,0,0,-1.15,0,0.5,0,0.5\n")
cli_case(replay_robot_file EXIT 0
  STDOUT "robot \\(file:.*aisle-robot\\.csv\\): [0-9]+ of [0-9]+ frames with a pose, [1-9][0-9]* stale"
  FILES <out>/r/trajectory.csv <out>/r/summary.json
  ARGS replay ${demo_args} --robot ${robot_in}/aisle-robot.csv --out <out>/r)
cli_case(replay_robot_bad_file EXIT 1 STDERR "bad-robot\\.csv:3: column qx\\.\\.: the quaternion's length is 0\\.70"
  ABSENT <out>/b/trajectory.csv <out>/b/summary.json
  ARGS replay ${demo_args} --robot ${robot_in}/bad-robot.csv --out <out>/b)
cli_case(replay_robot_missing_file EXIT 1 STDERR "no-robot\\.csv" ABSENT <out>/m/summary.json
  ARGS replay ${demo_args} --robot ${robot_in}/no-robot.csv --out <out>/m)
if(NOT TARGET handloco_ros)
  cli_case(replay_robot_ros_needs_ros EXIT 1 STDERR "built without ROS" ABSENT <out>/x/summary.json
    ARGS replay ${demo_args} --robot ros --out <out>/x)
endif()
cli_case(config_check_bad_collision EXIT 1
  STDERR "bad_collision\\.json:3: locomotion\\.collision\\.radius_m: must be > 0 and <= 10, got -1"
  ARGS config --check ${fixtures}/bad_collision.json)
cli_case(config_print_defaults_collision EXIT 0
  STDOUT "\"collision\": \\{ *\"enabled\": true, *\"radius_m\": 0\\.25, *\"margin_m\": 1\\.0"
  ARGS config --print-defaults)
if(HANDLOCO_WITH_RENDER)
  # The acceptance case: the demo at 5x translation gain stops in front of the wall (the eye never
  # nearer its points than the 0.25 m radius; the positions are checked in
  # CollisionPipe.DemoWithFiveTimesTheGainStopsInFrontOfTheWallAndPassesItWithoutTheMap).
  cli_case(replay_cloud_wall EXIT 0
    STDOUT "map .*wall\\.ply: [0-9]+ points, indexed in .*operator: [0-9.e+-]+ s arm raised, 0 homes, [1-9][0-9]* collisions.*collision: [1-9][0-9]* frames limited, min clearance 0\\.25"
    FILES <out>/wall/summary.json
    ARGS replay ${demo_args} --config ${fixtures}/gain5.json --cloud ${fixtures}/wall.ply --out <out>/wall)
  # Orbit: in the bundled warehouse the demo's pointing aims at a shelf 3.9 m ahead and the turn
  # pivots about the point it picks (the wall fixture is behind the fingertip by then); the
  # geometry is checked in OrbitPipe.* and XrGraphics.WithAMapTheOrbitTargetIsPickedDrawnAndAsInReplay.
  cli_case(replay_cloud_orbit EXIT 0 STDOUT "orbit: 1 picked target\\(s\\) turned about"
    FILES <out>/orbit/trajectory.csv
    ARGS replay ${demo_args} --rotation-pivot pointed --cloud ${PROJECT_SOURCE_DIR}/assets/scenes/warehouse.ply
         --out <out>/orbit)
  cli_case(replay_orbit_needs_a_map EXIT 0 STDERR "rotation pivot 'pointed' needs a map \\(--cloud\\)"
    FILES <out>/no_map/trajectory.csv
    ARGS replay ${demo_args} --rotation-pivot pointed --out <out>/no_map)
  cli_case(replay_cloud_collision_off EXIT 0 STDOUT "wall\\.ply: [0-9]+ points.*\\(locomotion\\.collision off\\)"
    FILES <out>/off/summary.json
    ARGS replay ${demo_args} --config ${fixtures}/gain5_no_collision.json --cloud ${fixtures}/wall.ply --out <out>/off)
  cli_case(replay_cloud_truncated EXIT 1 STDERR "truncated\\.ply:.*" ABSENT <out>/bad/summary.json <out>/bad/trajectory.csv
    ARGS replay ${demo_args} --cloud ${fixtures}/truncated.ply --out <out>/bad)
  cli_case(replay_cloud_missing EXIT 1 STDERR "no_such\\.ply" ABSENT <out>/missing/summary.json
    ARGS replay ${demo_args} --cloud ${fixtures}/no_such.ply --out <out>/missing)
  cli_case(replay_help_cloud EXIT 0 STDOUT "--cloud.*locomotion\\.collision\\.radius_m" ARGS replay --help)
  # Teleport (docs/locomotion.md): the scripted aim-hold-squeeze in the bundled warehouse jumps
  # once; the geometry is checked in TeleportMeasured.*. Off, the same capture never jumps.
  cli_case(synth_script_teleport EXIT 0 STDOUT "synth: [0-9]+ rows .*-> .*teleport\\.capture\\.csv"
    FILES <out>/teleport.capture.csv ARGS synth --script teleport --rate 72 --out <out>/teleport.capture.csv)
  handloco_test_output(teleport_capture cli.synth_script_teleport)
  set_tests_properties(cli.synth_script_teleport PROPERTIES FIXTURES_SETUP cli_teleport_capture)
  set(shipped_pose --model ${PROJECT_SOURCE_DIR}/assets/models/gesture-pose.json)
  cli_case(replay_cloud_teleport EXIT 0 STDOUT "teleport: 1 teleport\\(s\\)" FILES <out>/tp/trajectory.png
    ARGS replay --capture ${teleport_capture}/teleport.capture.csv ${shipped_pose} --teleport --plot
         --cloud ${PROJECT_SOURCE_DIR}/assets/scenes/warehouse.ply --out <out>/tp)
  cli_case(replay_cloud_teleport_off EXIT 0 STDOUT "0 homes" FILES <out>/off/summary.json
    ARGS replay --capture ${teleport_capture}/teleport.capture.csv ${shipped_pose}
         --cloud ${PROJECT_SOURCE_DIR}/assets/scenes/warehouse.ply --out <out>/off)
  cli_case(replay_demo_never_teleports EXIT 0 STDOUT "teleport: 0 teleport\\(s\\)" FILES <out>/demo/summary.json
    ARGS replay ${demo_args} --teleport --ground --cloud ${PROJECT_SOURCE_DIR}/assets/scenes/warehouse.ply --out <out>/demo)
  cli_case(replay_teleport_needs_a_map EXIT 0 STDERR "teleport needs a map \\(--cloud\\)" FILES <out>/nomap/summary.json
    ARGS replay --capture ${teleport_capture}/teleport.capture.csv ${shipped_pose} --teleport --out <out>/nomap)
  set_tests_properties(cli.replay_cloud_teleport cli.replay_cloud_teleport_off cli.replay_teleport_needs_a_map
    PROPERTIES FIXTURES_REQUIRED cli_teleport_capture)
  # Ground following over the terrain course: the scripted ramp walk at 4x gain.
  cli_case(cloud_scene_terrain EXIT 0 STDOUT "scene: terrain course, [0-9]+ points \\(seed 1\\)"
    FILES <out>/terrain.ply <out>/terrain.json ARGS cloud scene --terrain --out <out>/terrain.ply)
  handloco_test_output(terrain_scene cli.cloud_scene_terrain)
  cli_case(synth_script_ramp_walk EXIT 0 STDOUT "synth: [0-9]+ rows" FILES <out>/ramp.capture.csv
    ARGS synth --script ramp-walk --out <out>/ramp.capture.csv)
  handloco_test_output(ramp_capture cli.synth_script_ramp_walk)
  set_tests_properties(cli.cloud_scene_terrain cli.synth_script_ramp_walk PROPERTIES FIXTURES_SETUP cli_terrain)
  cli_case(replay_cloud_ground EXIT 0 STDOUT "ground: [0-9]+ of [0-9]+ frames followed the floor"
    FILES <out>/ground/trajectory.csv
    ARGS replay --capture ${ramp_capture}/ramp.capture.csv ${shipped_pose} --ground --config ${fixtures}/gain4.json
         --cloud ${terrain_scene}/terrain.ply --out <out>/ground)
  set_tests_properties(cli.replay_cloud_ground PROPERTIES FIXTURES_REQUIRED "cli_fixtures;cli_terrain")
  # The robot drawn along a rendered replay (its pixels: tests/render test_vk_replay_frames).
  cli_case(replay_robot_render EXIT 0 STDOUT "replay: rendered 2 frames"
    FILES <out>/frames/frame_000000.png <out>/r/trajectory.csv
    ARGS replay ${demo_args} --robot ${robot_in}/aisle-robot.csv --out <out>/r --render <out>/frames --every 1000
         --size 160x120 --cloud ${PROJECT_SOURCE_DIR}/assets/scenes/warehouse.ply)
  cli_case(synth_script_unknown EXIT 2 STDERR "--script" ARGS synth --script juggle --out <out>/x.csv)
  cli_case(synth_script_not_with_the_demo EXIT 2 STDERR "excludes" ARGS synth --script teleport --demo --out <out>/x.csv)
else()
  # Without render/ there is no loader: --cloud is a usage error that says so, and nothing is written.
  cli_case(replay_cloud_needs_render EXIT 2 STDERR "--cloud.*built without point-cloud support"
    ABSENT <out>/x/summary.json
    ARGS replay ${demo_args} --cloud ${fixtures}/wall.ply --out <out>/x)
endif()

# compare_trajectories: do two trajectory.csv files agree (text cells equal, numbers within 1e-6)?
# Checked on planted pairs here; the Windows build uses it against the native build below.
add_executable(compare_trajectories compare_trajectories.cpp)
handloco_warnings(compare_trajectories)
set(compare_in ${HANDLOCO_TEST_INPUT_ROOT}/compare_trajectories)
set(trajectory_header "t_ns,hand,gesture,p_fist,p_pointing,mode,view_px,target_x")
file(WRITE ${compare_in}/a.csv "${trajectory_header}\n0,right,fist,0.9,0.1,translate,0.25,\n1,right,fist,0.9,0.1,translate,0.5,\n")
file(WRITE ${compare_in}/near.csv "${trajectory_header}\n0,right,fist,0.9,0.1,translate,0.2500004,\n1,right,fist,0.9000001,0.1,translate,0.5,\n")
file(WRITE ${compare_in}/moved.csv "${trajectory_header}\n0,right,fist,0.9,0.1,translate,0.25,\n1,right,fist,0.9,0.1,translate,0.501,\n")
file(WRITE ${compare_in}/other_mode.csv "${trajectory_header}\n0,right,fist,0.9,0.1,translate,0.25,\n1,right,fist,0.9,0.1,fixed,0.5,\n")
set(compare $<TARGET_FILE:compare_trajectories>)
handloco_cli_case(cli.compare_trajectories_within_tolerance PROGRAM ${compare} EXIT 0
  STDOUT "2 rows, 8 columns; largest differences: p_fist 1e-07 view_px 4e-07.*the same within 1e-06"
  ARGS ${compare_in}/a.csv ${compare_in}/near.csv)
handloco_cli_case(cli.compare_trajectories_catches_a_moved_view PROGRAM ${compare} EXIT 1
  STDOUT "row 2, view_px: 0\\.5 against 0\\.501.*1 cells differ"
  ARGS ${compare_in}/a.csv ${compare_in}/moved.csv)
handloco_cli_case(cli.compare_trajectories_catches_another_mode PROGRAM ${compare} EXIT 1
  STDOUT "row 2, mode: translate against fixed"
  ARGS ${compare_in}/a.csv ${compare_in}/other_mode.csv)

# The Windows build's replays against the native build's, on the bundled demo and on other
# settings: the same gestures and modes, the view within 1e-6. HANDLOCO_NATIVE_HANDLOCO is a
# native handloco (scripts/test passes the full build's); without it these cases are absent.
set(HANDLOCO_NATIVE_HANDLOCO "" CACHE FILEPATH "A native handloco to compare the cross build's results with")
if(CMAKE_CROSSCOMPILING AND HANDLOCO_NATIVE_HANDLOCO)
  set(assets ${PROJECT_SOURCE_DIR}/assets)
  function(compare_with_native name)
    handloco_test_output(dir cli.windows_equals_native_${name})
    string(REPLACE ";" "|" joined "${ARGN}")
    add_test(NAME cli.windows_equals_native_${name} COMMAND ${CMAKE_COMMAND}
      -DNATIVE=${HANDLOCO_NATIVE_HANDLOCO} -DPROGRAM=$<TARGET_FILE:handloco> -DCOMPARE=${compare}
      "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}" -DOUT_DIR=${dir} "-DARGS=${joined}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/CompareWithNative.cmake)
  endfunction()
  compare_with_native(demo_pose replay --capture ${assets}/captures/demo.capture.csv
    --events ${assets}/captures/demo.events.csv --model ${assets}/models/gesture-pose.json --out <run>)
  compare_with_native(demo_position replay --capture ${assets}/captures/demo.capture.csv
    --model ${assets}/models/gesture-position.json --out <run>)
  compare_with_native(demo_translate_yaw replay --capture ${assets}/captures/demo.capture.csv
    --model ${assets}/models/gesture-pose.json --fist-mode translate_yaw --out <run>)
  compare_with_native(demo_pointed_pivot replay --capture ${assets}/captures/demo.capture.csv
    --model ${assets}/models/gesture-pose.json --rotation-pivot pointed --out <run>)
endif()

# The Windows zip (cmake/windows/Package.cmake), made, unpacked and run from an empty folder.
if(WIN32 AND CMAKE_CROSSCOMPILING)
  handloco_test_output(package_dir cli.windows_package_runs_unpacked)
  add_test(NAME cli.windows_package_runs_unpacked COMMAND ${CMAKE_COMMAND}
    -DCPACK=${CMAKE_CPACK_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DOBJDUMP=${CMAKE_OBJDUMP}
    "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}" -DOUT_DIR=${package_dir}
    -DREGISTER=${PROJECT_SOURCE_DIR}/tests/xr/windows/RegisterInWine.cmake
    -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckWindowsPackage.cmake)
  set_tests_properties(cli.windows_package_runs_unpacked PROPERTIES TIMEOUT 300)
endif()

# Paths that are not ASCII ("ünïcødé-手", "modèle", "ausgabe-é手"): the same replay, read from
# and written to such folders, on every platform (Windows: app/utf8_arguments.cpp, path_option.hpp).
set(utf8_in "${HANDLOCO_TEST_INPUT_ROOT}/ünïcødé-手")
file(MAKE_DIRECTORY "${utf8_in}")
file(COPY_FILE ${PROJECT_SOURCE_DIR}/assets/captures/demo.capture.csv "${utf8_in}/démo.capture.csv" ONLY_IF_DIFFERENT)
file(COPY_FILE ${PROJECT_SOURCE_DIR}/assets/models/gesture-pose.json "${utf8_in}/modèle-手.json" ONLY_IF_DIFFERENT)
cli_case(replay_utf8_paths EXIT 0 STDOUT "1350 frames of the right hand -> [^ ]*ausgabe-é手.trajectory\\.csv"
  FILES "<out>/ausgabe-é手/trajectory.csv" "<out>/ausgabe-é手/summary.json" "<out>/ausgabe-é手/trajectory.png"
  ARGS replay --capture "${utf8_in}/démo.capture.csv" --model "${utf8_in}/modèle-手.json" --out "<out>/ausgabe-é手" --plot)
cli_case(replay_utf8_missing_capture EXIT 1 STDERR "ünïcødé-手.nicht-da\\.capture\\.csv"
  ARGS replay --capture "${utf8_in}/nicht-da.capture.csv" --model "${utf8_in}/modèle-手.json" --out "<out>/x")
