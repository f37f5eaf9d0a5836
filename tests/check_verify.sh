#!/usr/bin/env bash
# make verify must catch a committed result that its data do not give. Copies
# the committed tree (configs, data, paper, scripts) to a scratch folder
# outside git, where scripts/verify must pass; then changes one verdict cell
# of Figure 2 and one number of the report, and `scripts/verify BUILD fig2`
# (Figure 2's steps, the report and the paper's macros) must fail naming each
# file. With `clean`, only the first part: the drivers over every committed
# result, which is what another compiler's build needs of it (the second
# proves nothing a compiler could change). make test runs no other verify:
# the first part is make verify, on what git tracks.
#
#   tests/check_verify.sh SOURCE_DIR BUILD_DIR [clean]
#   (CTest: verify_detects_a_changed_result; verify_passes_the_committed_tree)
set -euo pipefail
source_dir=$(cd "$1" && pwd)
build_dir=$(cd "$2" && pwd)
mode=${3:-full}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cd "$source_dir"
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  git ls-files -z configs data paper scripts | xargs -0 cp --parents -t "$scratch"
else
  cp -r configs data paper scripts "$scratch"
fi

if ! "$scratch/scripts/verify" "$build_dir" > "$scratch/clean.log" 2>&1; then
  cat "$scratch/clean.log"
  echo "check_verify: verify fails on the committed tree itself"
  exit 1
fi
if [ "$mode" = clean ]; then
  echo "check_verify: verify passes the committed tree"
  exit 0
fi

# One verdict flipped, one figure of the report changed.
sed -i '0,/,differs,/s//,agrees,/' "$scratch/data/fig2/verdict.csv"
sed -i '0,/| 3\./s//| 4./' "$scratch/paper/report.md"
if "$scratch/scripts/verify" "$build_dir" fig2 > "$scratch/changed.log" 2>&1; then
  cat "$scratch/changed.log"
  echo "check_verify: verify passed a tree with a changed verdict and a changed report"
  exit 1
fi
for file in data/fig2/verdict.csv paper/report.md; do
  if ! grep -q "verify: $file differs" "$scratch/changed.log"; then
    cat "$scratch/changed.log"
    echo "check_verify: verify did not name $file"
    exit 1
  fi
done
echo "check_verify: verify passes the committed tree and names both changed files"
