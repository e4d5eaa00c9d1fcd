#pragma once

// The viewer page's parts, embedded at build time from output/viewer (three.js from npm, pinned by
// output/viewer/package-lock.json) by output/viewer/embed_assets.cmake.
namespace placegrasp::viewer_assets {

extern const char kThree[];          ///< three/build/three.module.min.js
extern const char kOrbitControls[];  ///< three/examples/jsm/controls/OrbitControls.js
extern const char kThreeLicense[];   ///< three/LICENSE (MIT)
extern const char kViewerScript[];   ///< output/viewer/viewer.js
extern const char kReplayScript[];   ///< output/viewer/replay.js
extern const char kPageTemplate[];   ///< output/viewer/view.html

}  // namespace placegrasp::viewer_assets
