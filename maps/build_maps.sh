#!/usr/bin/env bash
# Regenerates every synthetic map: plain-XML sources (src/make_plain.py) -> netconvert -> *.net.xml.
# The real-world networks (real_*.net.xml) are copies; see ATTRIBUTION.md.
set -euo pipefail
cd "$(dirname "$0")"
python3 src/make_plain.py
for name in straight_2lane curvy urban_grid narrow_street hairpin arterial; do
  netconvert --xml-validation never --no-turnarounds true --offset.disable-normalization true \
    --junctions.corner-detail 8 --default.junctions.radius 9 --no-warnings true \
    -n "src/$name.nod.xml" -e "src/$name.edg.xml" -o "$name.net.xml" > /dev/null
  echo "built $name.net.xml"
done
