# shellcheck shell=bash
# The shipped models' synthetic training sets, in one place: sourced by
# scripts/train-models, scripts/seed-spread, scripts/safeguard-table and
# scripts/real-data-protocols.
#
#   synthesize_training_sets HANDLOCO   writes train-*.capture.csv into the current folder
#   training_sets MODEL                 prints the files MODEL (pose | position) trains on

synthesize_training_sets() {
  local handloco=$1
  # Every family of the default mix (hard negatives drawn twice as often).
  "$handloco" synth --frames 10000 --seed 21 --out train-all.capture.csv
  "$handloco" synth --frames 5000 --seed 22 --families hard-negatives,pointing,fist --out train-hard.capture.csv
  # One camera's depth (MediaPipe): fingertips moved by 1 cm (sd) along the camera axis.
  "$handloco" synth --frames 5000 --seed 23 --depth-noise 0.01 --out train-depth.capture.csv
  # The same kind of hands as a position-only source and the converter deliver them
  # (orientations, palm and metacarpals derived from 21 positions), so the pose
  # model learns what it reads from MediaPipe as well as what a Quest reports.
  "$handloco" synth --frames 5000 --seed 24 --depth-noise 0.01 --derive-orientations --out train-derived.capture.csv
  # And again with the depth compressed toward the wrist (by a factor from [0.5, 1]), as
  # some MediaPipe models underestimate depth (a fist's fingers in its palm;
  # docs/synthesizer.md).
  "$handloco" synth --frames 5000 --seed 25 --depth-noise 0.01 --depth-compression 0.5 --derive-orientations \
    --out train-derived-compressed.capture.csv
  # Hands bent at the knuckles alone (a table-top hand), with depth noise and with
  # compression: what compressed depth makes of some real hands (the real ASL J)
  # looks like a fist to the position model unless it has seen these.
  "$handloco" synth --frames 3000 --seed 26 --depth-noise 0.01 --families knuckles-bent --out train-knuckles.capture.csv
  "$handloco" synth --frames 3000 --seed 27 --depth-noise 0.01 --depth-compression 0.5 --families knuckles-bent \
    --out train-knuckles-compressed.capture.csv
  # Second draws of the two compressed-depth sets (the default mix, the knuckle-bent
  # hands), for the position model: with one draw of each its real ASL S and its false
  # motions turned on the training seed (assets/models/README.md, "How much one training varies").
  "$handloco" synth --frames 5000 --seed 28 --depth-noise 0.01 --depth-compression 0.5 --out train-compressed.capture.csv
  "$handloco" synth --frames 3000 --seed 29 --depth-noise 0.01 --depth-compression 0.5 --families knuckles-bent \
    --out train-knuckles-compressed-2.capture.csv
}

training_sets() {
  local sets="train-all.capture.csv train-hard.capture.csv train-depth.capture.csv"
  if [[ $1 == pose ]]; then
    sets+=" train-derived.capture.csv train-derived-compressed.capture.csv"
  else
    # The position model reads only the 21 positions, which the derived sets leave as
    # drawn: to it train-derived would be a second depth-noise set (left out) and
    # train-derived-compressed a compressed-depth one; with it, the knuckle-bent hands and
    # the second draws of both compressed sets.
    sets+=" train-derived-compressed.capture.csv train-knuckles.capture.csv train-knuckles-compressed.capture.csv"
    sets+=" train-compressed.capture.csv train-knuckles-compressed-2.capture.csv"
  fi
  echo "$sets"
}
