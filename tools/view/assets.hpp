// The web viewer's assets, embedded at build time by tools/view/embed_assets.cmake from
// node_modules/three and tools/view/{viewer.js,viewer.css,page.html} (docs/WEB_EDITOR.md).
#pragma once

namespace meo::cli::view {

extern const bool kHaveThree;              // false: node_modules/three was absent at configure time
extern const char* const kStyle;           // viewer.css
extern const char* const kPage;            // page.html with {{TITLE}} {{MODE}} {{STYLE}} {{DATA}} {{SCRIPT}}
extern const char* const kScriptChunks[];  // three.js + OrbitControls + viewer.js, nullptr-terminated
extern const int kScriptChunkCount;

}  // namespace meo::cli::view
