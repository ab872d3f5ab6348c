#!/usr/bin/env bash
# Scale-out on an existing engine (issue 16, docs/batch.md "Sharding"): fly
# a matrix as 4 shards under GNU parallel, --merge them, and require the
# merged index to equal the unsharded run's, case for case.
#   shard_parallel_test.sh F111SIM MATRIX WORKDIR
set -euo pipefail
app="$1" matrix="$2" work="$3"
if ! command -v parallel > /dev/null; then
  echo "SKIP: GNU parallel is not installed (Debian package 'parallel', scripts/setup-deps.sh)"
  exit 77
fi
rm -rf "$work"
mkdir -p "$work"
"$app" batch "$matrix" --out "$work/whole" --jobs 2 --no-plots > "$work/whole.log"
parallel --halt now,fail=1 --jobs 2 \
  "$app" batch "$matrix" --out "$work/sharded" --jobs 1 --no-plots --shard {}/4 \
  '>' "$work/shard-{}.log" ::: 1 2 3 4
for k in 1 2 3 4; do
  test -s "$work/sharded/index.shard-$k-of-4.csv" || { echo "shard $k wrote no index"; exit 1; }
done
"$app" batch "$matrix" --out "$work/sharded" --merge 4 --no-plots > "$work/merge.log"

# Case for case: the same header, the same case ids in the same order, and
# every row (status, reason, figures) identical.
whole="$work/whole/index.csv" merged="$work/sharded/index.csv"
if ! diff <(head -1 "$whole") <(head -1 "$merged"); then
  echo "headers differ"
  exit 1
fi
cases=$(($(wc -l < "$whole") - 1))
if [ "$cases" -lt 4 ]; then
  echo "the matrix must have at least one case per shard, has $cases"
  exit 1
fi
if ! diff "$whole" "$merged"; then
  echo "the merged index differs from the unsharded run's (lines above)"
  exit 1
fi
for dir in "$work/whole" "$work/sharded"; do
  n=$(find "$dir" -name all.csv | wc -l)
  [ "$n" -eq "$cases" ] || { echo "$dir: $n case outputs for $cases cases"; exit 1; }
done
echo "4 shards under GNU parallel, merged: $cases cases identical to the unsharded run"
