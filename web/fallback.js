// Embedded in replay.html by a scout built without the viewer (no npm, or
// SCOUT_BUILD_VIEWER off). The replay data is in this file all the same.
document.getElementById("scout-app").textContent =
  "This replay was written by a scout built without its viewer script (no node/npm at build time). " +
  "The replay data is embedded in this file (script#scout-replay). Run scripts/install-deps.sh and " +
  "rebuild scout, then write the replay again.";
