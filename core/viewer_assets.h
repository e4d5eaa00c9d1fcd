#pragma once

// The viewer page's parts, embedded at build time from core/viewer (three.js from npm, pinned by
// core/viewer/package-lock.json) by core/viewer/embed_assets.cmake.
namespace placegrasp::viewer_assets {

extern const char kThree[];          ///< three/build/three.module.min.js
extern const char kOrbitControls[];  ///< three/examples/jsm/controls/OrbitControls.js
extern const char kThreeLicense[];   ///< three/LICENSE (MIT)
extern const char kViewerScript[];   ///< core/viewer/viewer.js
extern const char kPageTemplate[];   ///< core/viewer/view.html

}  // namespace placegrasp::viewer_assets
