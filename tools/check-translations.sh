#!/usr/bin/env bash
# Checks that translations/*.ts hold a finished translation of every tr() string in widgets/,
# app/studio/ and the few core files whose text the studio shows as it is (the live session's log
# lines: core/experiment/livesession.*). The rest of core/ is not scanned: its diagnostics stay
# English, as the CLI prints them; the registry's texts are translated in widgets/registrytexts.
#   tools/check-translations.sh [PROJECT_ROOT]
# Runs lupdate on temporary copies, so the .ts files are never touched, then lists per file the
# strings that are not translated (new in the sources, or unfinished) and those no longer in the
# sources. Exit 0 when every file is complete, 1 when one is not, 2 when lupdate is missing.
# LUPDATE names the lupdate program (default: lupdate on PATH, then Debian's /usr/lib/qt6/bin/lupdate).
set -euo pipefail
root=$(cd "${1:-$(dirname "$0")/..}" && pwd)
lupdate=${LUPDATE:-$(command -v lupdate || echo /usr/lib/qt6/bin/lupdate)}
if [[ ! -x "$lupdate" ]]; then
  echo "check-translations: lupdate not found at '$lupdate'; install qt6-l10n-tools or set LUPDATE" >&2
  exit 2
fi
shopt -s nullglob
tsfiles=("$root"/translations/*.ts)
if ((${#tsfiles[@]} == 0)); then
  echo "check-translations: no .ts files in $root/translations" >&2
  exit 1
fi
# Core files with tr() strings the studio shows (as app/studio/CMakeLists.txt lists them for lupdate).
coresources=()
for f in core/experiment/livesession.h core/experiment/livesession.cpp; do
  [[ -f "$root/$f" ]] && coresources+=("$f")
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

status=0
for ts in "${tsfiles[@]}"; do
  name=$(basename "$ts")
  cp "$ts" "$tmp/$name"
  # Obsolete entries are kept (no -no-obsolete), so strings gone from the sources show as vanished.
  (cd "$root" && "$lupdate" -silent -locations none -I . widgets app/studio "${coresources[@]}" -ts "$tmp/$name") >"$tmp/lupdate.log" 2>&1 || {
    echo "check-translations: lupdate failed on $name:" >&2
    cat "$tmp/lupdate.log" >&2
    exit 2
  }
  # One line per message: "state<TAB>context<TAB>source", the state being the translation's type
  # (empty when finished). Sources may span lines; XML escapes are undone for reading.
  awk '
    function unescape(s) {
      gsub(/&lt;/, "<", s); gsub(/&gt;/, ">", s); gsub(/&quot;/, "\"", s); gsub(/&apos;/, "'\''", s)
      gsub(/&amp;/, "\\&", s); gsub(/\n/, "\\n", s); return s
    }
    /<name>/ { ctx = $0; sub(/.*<name>/, "", ctx); sub(/<\/name>.*/, "", ctx) }
    /<source>/ { insrc = 1; src = "" }
    insrc { line = $0; if (src == "") sub(/.*<source>/, "", line); else src = src "\n"
            if (line ~ /<\/source>/) { sub(/<\/source>.*/, "", line); insrc = 0 }
            src = src line; next }
    /<translation/ { state = ""; if (match($0, /type="[a-z]+"/)) state = substr($0, RSTART + 6, RLENGTH - 7)
                     printf "%s\t%s\t%s\n", state, ctx, unescape(src) }
  ' "$tmp/$name" >"$tmp/messages"
  total=$(awk -F'\t' '$1 != "vanished" && $1 != "obsolete"' "$tmp/messages" | wc -l)
  missing=$(awk -F'\t' '$1 == "unfinished"' "$tmp/messages" | wc -l)
  stale=$(awk -F'\t' '$1 == "vanished" || $1 == "obsolete"' "$tmp/messages" | wc -l)
  awk -F'\t' -v f="$name" '$1 == "unfinished" { printf "%s: not translated: %s: \"%s\"\n", f, $2, $3 }' "$tmp/messages"
  awk -F'\t' -v f="$name" '$1 == "vanished" || $1 == "obsolete" { printf "%s: no longer in the sources: %s: \"%s\"\n", f, $2, $3 }' "$tmp/messages"
  if ((missing == 0 && stale == 0)); then
    echo "$name: all $total strings translated"
  else
    echo "$name: $missing of $total strings not translated, $stale no longer in the sources; update it with lupdate (translations/README.md)"
    status=1
  fi
done
exit $status
