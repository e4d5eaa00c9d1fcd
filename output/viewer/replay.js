// The placegrasp trial replay: draws the data block that `placegrasp trial --html` writes into the
// page (README "Physics trials"): the static scene, and per trial the object and the gripper at
// each keyframe. World frame z-up; poses are 4x4 matrices in column-major order.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const data = JSON.parse(document.getElementById('placegrasp-data').textContent);
const status = document.getElementById('status');

const stageColours = {
  pregrasp: '#bbbbbb', approach: '#6fa8dc', close: '#3d85c6', lift: '#93c47d', transfer: '#6aa84f',
  'pre-place': '#38761d', place: '#f1c232', open: '#e69138', retreat: '#b45f06', settle: '#8e7cc3',
};

function material(colour) {
  return new THREE.MeshStandardMaterial({ color: colour, roughness: 0.7, metalness: 0.0,
                                          side: THREE.DoubleSide });
}
function matrix(columnMajor) {
  return new THREE.Matrix4().fromArray(columnMajor);
}
function triangleGeometry(mesh) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(mesh.positions, 3));
  geometry.setIndex(mesh.triangles);
  geometry.computeVertexNormals();
  return geometry;
}

const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf4f4f4);
scene.add(new THREE.Mesh(triangleGeometry(data.environment), material(0x9a9a9a)));
const object = new THREE.Mesh(triangleGeometry(data.object), material(0x3f73e6));
object.matrixAutoUpdate = false;
scene.add(object);

// The gripper: its boxes (or a mesh gripper's parts, unit-scaled) in G; each finger slides by
// half the width along ±y of G.
const gripper = new THREE.Group();
gripper.matrixAutoUpdate = false;
const unitBox = new THREE.BoxGeometry(1, 1, 1);
const fingers = [];
for (const box of data.gripper) {
  const geometry = box.mesh ? triangleGeometry(box.mesh) : unitBox;
  const mesh = new THREE.Mesh(geometry, material(0xffd900));
  mesh.matrixAutoUpdate = false;
  fingers.push({ mesh, base: matrix(box.pose), size: box.size || [1, 1, 1], slide: box.slide });
  gripper.add(mesh);
}
scene.add(gripper);

function show(trial, index) {
  const k = trial.keyframes[index];
  object.matrix.copy(matrix(k.object));
  gripper.matrix.copy(matrix(k.gripper));
  for (const f of fingers) {
    f.mesh.matrix.makeTranslation(0, f.slide * k.width, 0).multiply(f.base)
      .multiply(new THREE.Matrix4().makeScale(...f.size));
  }
  scene.updateMatrixWorld(true);
}

// Renderer and camera framing the first trial's whole motion.
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.setSize(window.innerWidth, window.innerHeight);
document.body.appendChild(renderer.domElement);
scene.add(new THREE.HemisphereLight(0xffffff, 0x606060, 2.0));
const sun = new THREE.DirectionalLight(0xffffff, 1.5);
sun.position.set(1, -2, 3);
scene.add(sun);
const bounds = new THREE.Box3();
for (const k of data.trials[0].keyframes) {
  bounds.expandByPoint(new THREE.Vector3().setFromMatrixPosition(matrix(k.object)));
  bounds.expandByPoint(new THREE.Vector3().setFromMatrixPosition(matrix(k.gripper)));
}
const sphere = bounds.getBoundingSphere(new THREE.Sphere());
const radius = Math.max(sphere.radius, 0.1);
const camera = new THREE.PerspectiveCamera(45, window.innerWidth / window.innerHeight,
                                           radius / 100, radius * 100);
camera.up.set(0, 0, 1);
camera.position.copy(sphere.center).add(new THREE.Vector3(1.2, -1.6, 1.0).multiplyScalar(radius * 1.2));
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.copy(sphere.center);
controls.update();
function render() { renderer.render(scene, camera); }
controls.addEventListener('change', render);
window.addEventListener('resize', () => {
  camera.aspect = window.innerWidth / window.innerHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(window.innerWidth, window.innerHeight);
  render();
});

// Controls: trial picker, play/pause, slider, the stage timeline and the current stage.
const panel = document.getElementById('legend');
const picker = document.createElement('select');
data.trials.forEach((t, i) => {
  const option = document.createElement('option');
  option.value = i;
  option.textContent = `grasp ${t.grasp}: ${t.success ? 'success' : 'failure'} (${t.stage})`;
  picker.append(option);
});
const play = document.createElement('button');
play.id = 'play';
play.textContent = 'play';
const slider = document.createElement('input');
slider.type = 'range';
slider.id = 'time';
slider.min = 0;
slider.style.width = '320px';
const timeline = document.createElement('div');
timeline.id = 'timeline';
timeline.style.cssText = 'display:flex;height:10px;width:320px;margin:4px 0;';
const label = document.createElement('div');
label.id = 'stage';
panel.append(picker, document.createElement('br'), play, slider, timeline, label);

let trial = data.trials[0];
let frame = 0;
let playing = false;
function select(index) {
  trial = data.trials[index];
  slider.max = trial.keyframes.length - 1;
  timeline.replaceChildren();
  const frames = trial.keyframes;
  for (let i = 0; i < frames.length;) {
    let j = i;
    while (j < frames.length && frames[j].stage === frames[i].stage) ++j;
    const part = document.createElement('span');
    part.title = frames[i].stage;
    part.style.cssText = `flex:${j - i};background:${stageColours[frames[i].stage] || '#999'}`;
    timeline.append(part);
    i = j;
  }
  document.getElementById('summary').textContent =
    `grasp ${trial.grasp}: ${trial.success ? 'success' : 'failure'}\n${trial.stage}: ${trial.reason}`;
  seek(0);
}
function seek(index) {
  frame = Math.max(0, Math.min(index, trial.keyframes.length - 1));
  slider.value = frame;
  const k = trial.keyframes[frame];
  label.textContent = `t = ${k.t.toFixed(2)} s, ${k.stage}`;
  show(trial, frame);
  render();
}
picker.addEventListener('change', () => select(Number(picker.value)));
slider.addEventListener('input', () => seek(Number(slider.value)));
play.addEventListener('click', () => {
  playing = !playing;
  play.textContent = playing ? 'pause' : 'play';
  if (playing && frame >= trial.keyframes.length - 1) seek(0);
});
let last = 0;
function tick(now) {
  // Keyframes are 20 ms apart: advance in real time.
  if (playing && now - last >= 20) {
    last = now;
    if (frame < trial.keyframes.length - 1) seek(frame + 1);
    else { playing = false; play.textContent = 'play'; }
  }
  requestAnimationFrame(tick);
}
select(0);
// Start at the end of the first trial, where its verdict was made.
seek(trial.keyframes.length - 1);
requestAnimationFrame(tick);
status.dataset.trials = data.trials.length;
status.dataset.keyframes = trial.keyframes.length;
status.textContent = `${data.trials.length} trial(s); drag the slider or press play`;
