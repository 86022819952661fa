#!/usr/bin/env bash
# A campaign report as a person sees it in a browser: headless Chromium's screenshot of
# CAMPAIGN_DIR/report.html (default results/latest) into OUT.png (default
# results/showcase/campaign_report.png).
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-results/latest}
out=${2:-results/showcase/campaign_report.png}
[ -f "$dir/report.html" ] || { echo "error: $dir/report.html: no campaign report" >&2; exit 2; }
mkdir -p "$(dirname "$out")"
chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1300,1500 \
  --screenshot="$(realpath -m "$out")" "file://$(realpath "$dir")/report.html" 2>/dev/null
echo "$out"
