#!/usr/bin/env bash
# The main job: builds ontoplan if needed, then runs the default simulated mission (two AUVs,
# two pillars, with pillar knowledge), writing its log and picture to out/. Arguments go to
# `ontoplan mission` (e.g. scripts/run.sh sim/scenarios/wall.toml --no-pillars --seed 3).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
cmake --preset default > /dev/null
cmake --build --preset default --target ontoplan > /dev/null
ontoplan=build/default/cli/ontoplan
mkdir -p out
rm -f out/mission.db out/mission.db-wal out/mission.db-shm out/mission-kb.db*

"$ontoplan" mission "$@" --log out/mission.db --kb out/mission-kb.db --svg out/mission.svg
echo "(the mission log: sqlite3 out/mission.db 'SELECT time, kind, vehicle, detail FROM events')"
echo "(its knowledge base: build/default/cli/ontoplan query --db out/mission-kb.db '(?p rdf:type auv:Pillar) (?p auv:radius ?r)')"
