#!/usr/bin/env bash
# What a cloner reads must stand on its own: the user docs (README.md, docs/) name no paths
# outside the repository (../shared) and no tickets, and comments in the code say why, not which
# ticket ("issue 3"). Prints each offending line.
set -u
root="$1"
status=0
if hits=$(grep -nE '\.\./shared|DESIGN\.md' "$root/README.md" "$root"/docs/*.md); then
  echo "user docs must not point outside the repository (../shared, DESIGN.md); name the data folder (CROWD_DATA_DIR) or a folder README:"
  echo "$hits"
  status=1
fi
if hits=$(grep -rnEi '\b(issue|ticket)s? #?[0-9]+' "$root/README.md" "$root/docs" "$root/retarget" "$root/engine" \
            "$root/tools" "$root/shaders" "$root/assets" "$root/acquire" "$root/scenes" "$root/tests" "$root/benchmarks" \
            --include='*.md' --include='*.h' --include='*.cpp' --include='*.glsl' --include='*.comp' --include='*.vert' \
            --include='*.frag' --include='*.py' --include='*.sh' --include='*.txt' | grep -v "^$root/tests/architecture/check_docs.sh:"); then
  echo "docs and comments say what they mean, not which ticket asked for it:"
  echo "$hits"
  status=1
fi
[[ $status -eq 0 ]] && echo "the docs stand on their own and cite no tickets"
exit $status
