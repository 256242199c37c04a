#!/usr/bin/env bash
# detector/train.py refuses bad input with exit code 2, one message naming the file (and the json
# record), and nothing written into --out: no annotations/train.json, a json that is not COCO, wrong
# category ids, a bad record, an image file missing. Pure Python (a synthetic data folder).
#   train_bad_input_test.sh SOURCE_DIR
set -euo pipefail
source_dir=$1
train=${source_dir}/detector/train.py
scratch=$(mktemp -d "${TMPDIR:-/tmp}/tgrsim-detector-bad.XXXXXX")
trap 'rm -rf "${scratch}"' EXIT
/usr/bin/python3 "${source_dir}/tests/detector/make_fake_coco.py" "${scratch}/good" --frames 2

# expect_refusal NAME DATA_DIR TEXT...: exit code 2, every TEXT in stderr, no --out folder
expect_refusal() {
  local name=$1 data=$2
  shift 2
  local code=0
  /usr/bin/python3 "${train}" --data "${data}" --out "${scratch}/out_${name}" --max-steps 1 --threads 1 \
    2>"${scratch}/${name}.err" >/dev/null || code=$?
  if [[ ${code} -ne 2 ]]; then
    echo "${name}: exit code ${code}, expected 2" >&2; cat "${scratch}/${name}.err" >&2; exit 1
  fi
  for text in "$@"; do
    if ! grep -qF -- "${text}" "${scratch}/${name}.err"; then
      echo "${name}: message does not name '${text}':" >&2; cat "${scratch}/${name}.err" >&2; exit 1
    fi
  done
  if [[ -e "${scratch}/out_${name}" ]]; then
    echo "${name}: wrote into --out" >&2; exit 1
  fi
}

# variant NAME: a copy of the good folder to spoil
variant() { cp -r "${scratch}/good" "${scratch}/$1"; echo "${scratch}/$1"; }

expect_refusal no_folder "${scratch}/absent" "${scratch}/absent"

d=$(variant no_train); rm "${d}/annotations/train.json"
expect_refusal no_train "${d}" "${d}/annotations/train.json"

d=$(variant not_json); echo "not json" > "${d}/annotations/train.json"
expect_refusal not_json "${d}" "${d}/annotations/train.json" "JSON"

d=$(variant not_coco); echo '{"images": []}' > "${d}/annotations/train.json"
expect_refusal not_coco "${d}" "${d}/annotations/train.json" "'annotations'"

spoil() {  # spoil FILE PYTHON: edit the json `coco` in place
  /usr/bin/python3 -c "import json, sys; coco = json.load(open(sys.argv[1])); ${2}; json.dump(coco, open(sys.argv[1], 'w'))" "$1"
}
d=$(variant categories); spoil "${d}/annotations/train.json" "coco['categories'][1]['id'] = 7"
expect_refusal categories "${d}" "${d}/annotations/train.json" "categories"

d=$(variant category_id); spoil "${d}/annotations/train.json" "coco['annotations'][3]['category_id'] = 3"
expect_refusal category_id "${d}" "${d}/annotations/train.json" "annotations[3].category_id"

d=$(variant bbox); spoil "${d}/annotations/train.json" "coco['annotations'][2]['bbox'] = [1, 2, 3]"
expect_refusal bbox "${d}" "${d}/annotations/train.json" "annotations[2].bbox"

d=$(variant image_key); spoil "${d}/annotations/train.json" "del coco['images'][1]['file_name']"
expect_refusal image_key "${d}" "${d}/annotations/train.json" "images[1]" "file_name"

d=$(variant test_json); spoil "${d}/annotations/test.json" "coco['annotations'][0]['image_id'] = -5"
expect_refusal test_json "${d}" "${d}/annotations/test.json" "annotations[0].image_id"

d=$(variant missing_image); rm "${d}/images/TR01_original/000002.jpg"
expect_refusal missing_image "${d}" "${d}/images/TR01_original/000002.jpg" "images[3]"
echo "all refusals as expected"
