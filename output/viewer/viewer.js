// The placegrasp result viewer: draws the data block that `placegrasp view` writes into the page
// (README "Viewer"). World frame z-up; poses are 4x4 matrices in column-major order.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const data = JSON.parse(document.getElementById('placegrasp-data').textContent);
const status = document.getElementById('status');

const colours = {
  environment: 0x9a9a9a,
  object: 0x3f73e6,
  placedObject: 0x8cbfff,
  feasible: 0x1abf33,
  selected: 0xffd900,
  placingSet: 0x7a4fd6,
};

// Infeasible grasps by the result's reason, in the order the checks run.
const reasons = [
  ['pick_collision', 0x7a1010, 'pick collision (at g0)'],
  ['approach_collision', 0xff8c00, 'approach collision'],
  ['lift_collision', 0xb8860b, 'lift collision'],
  ['no_feasible_placement', 0xd91a1a, 'no feasible placement'],
  ['place_leg_collision', 0xe0409f, 'place leg collision'],
  ['retreat_collision', 0x8e44ad, 'retreat collision'],
  ['infeasible', 0xd91a1a, 'infeasible'],  // a result written before reasons had names
];
const reasonOf = (grasp) => (reasons.some(([name]) => name === grasp.reason) ? grasp.reason : 'infeasible');

function material(colour, options = {}) {
  return new THREE.MeshStandardMaterial({ color: colour, roughness: 0.7, metalness: 0.0, ...options });
}

function matrix(columnMajor) {
  return new THREE.Matrix4().fromArray(columnMajor);
}

function placed(object, pose) {
  object.matrixAutoUpdate = false;
  object.matrix.copy(matrix(pose));
  return object;
}

function triangleGeometry(mesh) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(mesh.positions, 3));
  geometry.setIndex(mesh.triangles);
  geometry.computeVertexNormals();
  return geometry;
}

// One gripper: its collision boxes (or a mesh gripper's parts, by index into
// data.gripper_parts) in the gripper frame G, placed at `pose` (X_WG).
const unitBox = new THREE.BoxGeometry(1, 1, 1);
const partGeometries = (data.gripper_parts || []).map(triangleGeometry);
function gripper(boxes, pose, boxMaterial) {
  const group = new THREE.Group();
  for (const box of boxes) {
    if (box.part !== undefined) {
      group.add(placed(new THREE.Mesh(partGeometries[box.part], boxMaterial), box.pose));
      continue;
    }
    const mesh = placed(new THREE.Mesh(unitBox, boxMaterial), box.pose);
    mesh.matrix.multiply(new THREE.Matrix4().makeScale(...box.size));
    group.add(mesh);
  }
  return placed(group, pose);
}

// Layers, each with a checkbox in the legend.
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf4f4f4);
const layers = {};
function layer(name) {
  layers[name] = new THREE.Group();
  scene.add(layers[name]);
  return layers[name];
}

layer('environment').add(new THREE.Mesh(triangleGeometry(data.environment),
                                        material(colours.environment, { side: THREE.DoubleSide })));
const objectGeometry = triangleGeometry(data.object);
layer('object').add(placed(new THREE.Mesh(objectGeometry, material(colours.object)), data.x0));

// Every grasp at g0; each one counts itself as drawn the first time the renderer draws it.
const drawn = new Set();
const materials = { feasible: material(colours.feasible) };
const selectedMaterial = material(colours.selected, { emissive: 0x665500 });
layer('feasible');
for (const [name, colour] of reasons) {
  layer(name);
  materials[name] = material(colour);
}
layer('selected');
const layerOf = (grasp, index) => (index === data.selected ? 'selected' : grasp.feasible ? 'feasible' : reasonOf(grasp));
data.grasps.forEach((grasp, index) => {
  const name = layerOf(grasp, index);
  const g = gripper(grasp.boxes, grasp.g0, name === 'selected' ? selectedMaterial : materials[name]);
  g.children[0].onAfterRender = () => drawn.add(index);
  layers[name].add(g);
});

// The selected grasp at its witness g_f, holding the object at x_f.
const witness = layer('witness');
if (data.selected >= 0 && data.grasps[data.selected].witness) {
  const chosen = data.grasps[data.selected];
  witness.add(gripper(chosen.boxes, chosen.witness.g_f, selectedMaterial));
  witness.add(placed(new THREE.Mesh(objectGeometry, material(colours.placedObject)), chosen.witness.x_f));
}

// The selected grasp's certified motions, as translucent ghosts along each segment and the
// path of its TCP.
const motions = layer('motions');
const ghostMaterial = material(colours.selected, { transparent: true, opacity: 0.18, depthWrite: false });
const pathMaterial = new THREE.LineBasicMaterial({ color: 0x806c00 });
for (const motion of data.motions) {
  for (const pose of motion.poses) motions.add(gripper(motion.boxes, pose, ghostMaterial));
  const first = motion.poses[0], last = motion.poses[motion.poses.length - 1];
  const path = new THREE.BufferGeometry().setFromPoints([
    new THREE.Vector3(first[12], first[13], first[14]), new THREE.Vector3(last[12], last[13], last[14])]);
  motions.add(new THREE.Line(path, pathMaterial));
}

// The sampled placing set: a small frame at every x_f (object origin and axes).
const placingSet = layer('placingSet');
const origins = [];
for (const pose of data.placements) {
  placingSet.add(placed(new THREE.AxesHelper(data.frame_size), pose));
  origins.push(pose[12], pose[13], pose[14]);
}
const originGeometry = new THREE.BufferGeometry();
originGeometry.setAttribute('position', new THREE.Float32BufferAttribute(origins, 3));
placingSet.add(new THREE.Points(originGeometry, new THREE.PointsMaterial({
  color: colours.placingSet, size: data.frame_size / 3 })));
placingSet.visible = false;

// Renderer, camera framing the whole scene, orbit controls; drawn on demand.
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.setSize(window.innerWidth, window.innerHeight);
document.body.appendChild(renderer.domElement);
scene.add(new THREE.HemisphereLight(0xffffff, 0x606060, 2.0));
const sun = new THREE.DirectionalLight(0xffffff, 1.5);
sun.position.set(1, -2, 3);
scene.add(sun);

// The camera frames the object and the grippers (the environment may be a whole room).
scene.updateMatrixWorld(true);
const bounds = new THREE.Box3();
for (const name of ['object', 'feasible', 'selected', 'witness', ...reasons.map(([name]) => name)]) {
  bounds.expandByObject(layers[name]);
}
if (bounds.isEmpty()) bounds.setFromObject(scene);
const sphere = bounds.getBoundingSphere(new THREE.Sphere());
const radius = Math.max(sphere.radius, 1e-3);
const camera = new THREE.PerspectiveCamera(45, window.innerWidth / window.innerHeight,
                                           radius / 100, radius * 100);
camera.up.set(0, 0, 1);
camera.position.copy(sphere.center).add(new THREE.Vector3(1.2, -1.6, 1.0).multiplyScalar(radius * 1.3));
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.copy(sphere.center);
controls.update();

function render() {
  renderer.render(scene, camera);
}
controls.addEventListener('change', render);
window.addEventListener('resize', () => {
  camera.aspect = window.innerWidth / window.innerHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(window.innerWidth, window.innerHeight);
  render();
});

// Legend: one checkbox per layer, with its colour and count.
const counts = {};
data.grasps.forEach((g, i) => { counts[layerOf(g, i)] = (counts[layerOf(g, i)] || 0) + 1; });
const entries = [
  ['environment', colours.environment, 'environment'],
  ['object', colours.object, 'object at x0'],
  ['feasible', colours.feasible, `feasible grasps (${counts.feasible || 0})`],
  ...reasons.filter(([name]) => counts[name]).map(([name, colour, label]) => [name, colour, `${label} (${counts[name]})`]),
  ['selected', colours.selected, data.selected >= 0 ? `selected grasp ${data.grasps[data.selected].id}` : 'no grasp selected'],
  ['witness', colours.placedObject, 'selected grasp at g_f, object at x_f'],
  ...(data.motions.length ? [['motions', colours.selected, 'selected grasp\'s motions: approach, lift, place leg, retreat']] : []),
  ['placingSet', colours.placingSet, `placing set: x_f origins, axes x red y green z blue (${data.placements.length} of ${data.placements_total})`],
];
const legend = document.getElementById('legend');
for (const [name, colour, label] of entries) {
  const row = document.createElement('label');
  const box = document.createElement('input');
  box.type = 'checkbox';
  box.checked = layers[name].visible;
  box.dataset.layer = name;
  box.addEventListener('change', () => { layers[name].visible = box.checked; render(); });
  const swatch = document.createElement('span');
  swatch.className = 'swatch';
  swatch.style.background = '#' + colour.toString(16).padStart(6, '0');
  row.append(box, swatch, label);
  legend.append(row);
}
document.getElementById('summary').textContent = data.summary;

render();
status.dataset.grippersDrawn = drawn.size;
status.dataset.grippersTotal = data.grasps.length;
status.textContent = `drew ${drawn.size} of ${data.grasps.length} grippers`;
