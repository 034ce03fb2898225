// The parts of three.js the viewer uses (tools/view/viewer.js reads them from the THREE object this
// leaves in scope). esbuild bundles this file minified and tree-shaken at build time
// (tools/CMakeLists.txt, docs/WEB_EDITOR.md, "How the page is built"): only what these names reach
// goes into each page. A name added to viewer.js must be added here too.
export {
  WebGLRenderer, Scene, PerspectiveCamera, Color, HemisphereLight, DirectionalLight, GridHelper,
  InstancedMesh, SphereGeometry, CylinderGeometry, MeshLambertMaterial, Matrix4, Vector3, Quaternion,
  DynamicDrawUsage,
} from 'three';
export { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
