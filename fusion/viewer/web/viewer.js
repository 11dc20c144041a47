// The tcap 3D viewer page: draws the scene and frames the server sends over /ws (message
// layout: fusion/viewer/viewer_frame.h). A finished run (scene.frames > 0) is played by
// asking for frames ({"get": f}); live frames are pushed. The page records what it drew in
// <body data-people data-frame data-frames-drawn> and the title, for scripts and tests.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

// BODY_25 bones (OpenPose order), then the hand's (OpenPose hand, relative to the wrist).
const BODY_BONES = [[1, 8], [1, 2], [1, 5], [2, 3], [3, 4], [5, 6], [6, 7], [8, 9], [9, 10], [10, 11],
  [8, 12], [12, 13], [13, 14], [1, 0], [0, 15], [15, 17], [0, 16], [16, 18], [14, 19], [19, 20], [14, 21],
  [11, 22], [22, 23], [11, 24]];
const HAND_BONES = [];
for (let finger = 0; finger < 5; ++finger)
  for (let k = 0; k < 4; ++k) HAND_BONES.push([k === 0 ? 0 : 4 * finger + k, 4 * finger + k + 1]);
const BODY = 25, HAND = 21;
const PALETTE = [0xe6194b, 0x3cb44b, 0x4363d8, 0xf58231, 0x911eb4, 0x42d4f4, 0xf032e6, 0xbfef45,
  0xfabed4, 0x469990];

const view = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.setSize(window.innerWidth, window.innerHeight);
view.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x1b1d22);
scene.add(new THREE.HemisphereLight(0xffffff, 0x404050, 2.0));
const sun = new THREE.DirectionalLight(0xffffff, 1.5);
scene.add(sun);
const camera = new THREE.PerspectiveCamera(50, window.innerWidth / window.innerHeight, 0.05, 200);
const controls = new OrbitControls(camera, renderer.domElement);
window.addEventListener('resize', () => {
  camera.aspect = window.innerWidth / window.innerHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(window.innerWidth, window.innerHeight);
});

let faces = null;        // Uint32Array of the body mesh's triangles (the scene message)
let firstFrame = 0;
let frameCount = 0;      // frames of a finished run; 0 live
let fps = 25;
let playing = true;
let requested = -1;      // frame asked for and not yet received
let framesDrawn = 0;
const people = new Map();  // id -> {group, bones, parts, face, mesh}
const socket = new WebSocket(`ws://${location.host}/ws`);

function colour(id) { return PALETTE[((id % PALETTE.length) + PALETTE.length) % PALETTE.length]; }

// The world axis nearest to "up": the cameras' image "down" direction averaged, reversed.
function worldUp(cameras) {
  const up = new THREE.Vector3();
  for (const c of cameras) up.sub(new THREE.Vector3(...c.corners[3]).sub(new THREE.Vector3(...c.corners[0])));
  const a = [Math.abs(up.x), Math.abs(up.y), Math.abs(up.z)];
  const axis = a.indexOf(Math.max(...a));
  const out = new THREE.Vector3();
  out.setComponent(axis, Math.sign(up.getComponent(axis)) || 1);
  return out;
}

function drawCameras(cameras) {
  const points = [];
  for (const c of cameras) {
    const corners = c.corners.map((p) => new THREE.Vector3(...p));
    const centre = new THREE.Vector3(...c.center);
    for (let i = 0; i < 4; ++i) points.push(centre, corners[i], corners[i], corners[(i + 1) % 4]);
  }
  scene.add(new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(points),
    new THREE.LineBasicMaterial({ color: 0xcccc66 })));
}

function frameView(cameras) {
  const up = worldUp(cameras);
  camera.up.copy(up);
  const grid = new THREE.GridHelper(10, 20, 0x555566, 0x33343c);
  grid.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), up);
  scene.add(grid);
  const centre = new THREE.Vector3();
  for (const c of cameras) centre.add(new THREE.Vector3(...c.center));
  if (cameras.length) centre.divideScalar(cameras.length);
  centre.sub(up.clone().multiplyScalar(centre.dot(up) - 0.9));  // look at chest height above the floor
  let radius = 3;
  for (const c of cameras) radius = Math.max(radius, centre.distanceTo(new THREE.Vector3(...c.center)));
  const side = new THREE.Vector3(1, 1, 1).sub(up).normalize();
  camera.position.copy(centre).addScaledVector(side, 1.3 * radius).addScaledVector(up, 0.8 * radius);
  controls.target.copy(centre);
  sun.position.copy(centre).addScaledVector(up, 10).addScaledVector(side, 5);
  controls.update();
}

function onScene(msg) {
  faces = Uint32Array.from(msg.faces.flat());
  firstFrame = msg.first_frame;
  frameCount = msg.frames;
  if (msg.fps > 0) fps = msg.fps;
  drawCameras(msg.cameras);
  frameView(msg.cameras);
  if (frameCount > 0) {
    const slider = document.getElementById('slider');
    slider.min = firstFrame;
    slider.max = firstFrame + frameCount - 1;
    slider.addEventListener('input', () => { request(Number(slider.value)); });
    document.getElementById('play').addEventListener('click', () => {
      playing = !playing;
      document.getElementById('play').textContent = playing ? 'Pause' : 'Play';
      if (playing && requested < 0) request(next(Number(slider.value)));
    });
    document.getElementById('timeline').style.display = 'flex';
    request(firstFrame);
  }
}

// The frame after `frame`, wrapping to the first.
function next(frame) { return firstFrame + ((frame - firstFrame + 1) % frameCount); }

function request(frame) {
  requested = frame;
  socket.send(JSON.stringify({ get: frame }));
}

function makePerson(id) {
  const line = new THREE.LineBasicMaterial({ color: colour(id) });
  const group = new THREE.Group();
  const p = {
    group,
    bones: new THREE.LineSegments(new THREE.BufferGeometry(), line),
    parts: new THREE.LineSegments(new THREE.BufferGeometry(), line),
    face: new THREE.Points(new THREE.BufferGeometry(), new THREE.PointsMaterial({ color: 0xffffff, size: 0.012 })),
    joints: new THREE.Points(new THREE.BufferGeometry(), new THREE.PointsMaterial({ color: colour(id), size: 0.04 })),
    mesh: new THREE.Mesh(new THREE.BufferGeometry(), new THREE.MeshLambertMaterial({
      color: colour(id), transparent: true, opacity: 0.55, side: THREE.DoubleSide, depthWrite: false })),
  };
  group.add(p.bones, p.parts, p.face, p.joints, p.mesh);
  scene.add(group);
  return p;
}

// Segment endpoints of `bones` (offset into the keypoints) whose two ends were estimated.
function segments(keypoints, bones, offset) {
  const out = [];
  for (const [a, b] of bones) {
    const p = keypoints[offset + a], q = keypoints[offset + b];
    if (p && q && p[3] > 0 && q[3] > 0) out.push(p[0], p[1], p[2], q[0], q[1], q[2]);
  }
  return new THREE.Float32BufferAttribute(out, 3);
}

function points(keypoints, begin, end) {
  const out = [];
  for (let i = begin; i < Math.min(end, keypoints.length); ++i)
    if (keypoints[i][3] > 0) out.push(keypoints[i][0], keypoints[i][1], keypoints[i][2]);
  return new THREE.Float32BufferAttribute(out, 3);
}

function drawPerson(p, person) {
  const k = person.keypoints;
  p.bones.geometry.setAttribute('position', segments(k, BODY_BONES, 0));
  const hands = k.length >= BODY + 2 * HAND
    ? [...segments(k, HAND_BONES, BODY).array, ...segments(k, HAND_BONES, BODY + HAND).array] : [];
  p.parts.geometry.setAttribute('position', new THREE.Float32BufferAttribute(hands, 3));
  p.face.geometry.setAttribute('position', points(k, BODY + 2 * HAND, k.length));
  p.joints.geometry.setAttribute('position', points(k, 0, BODY));
  for (const g of [p.bones, p.parts, p.face, p.joints]) g.geometry.computeBoundingSphere();
  p.mesh.visible = person.vertices.length > 0 && faces !== null;
  if (p.mesh.visible) {
    const geometry = p.mesh.geometry;
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(person.vertices.flat(), 3));
    if (!geometry.index) geometry.setIndex(new THREE.BufferAttribute(faces, 1));
    geometry.computeVertexNormals();
    geometry.computeBoundingSphere();
  }
}

function drawNodes(nodes) {
  const rows = nodes.map((n) => `<tr><td>${n.name}</td><td>${n.latency_ms < 0 ? '-' : n.latency_ms.toFixed(1)}</td>` +
    `<td>${n.fps < 0 ? '-' : n.fps.toFixed(1)}</td></tr>`);
  document.getElementById('nodes').innerHTML = nodes.length
    ? `<tr><th>node</th><th>latency ms</th><th>fps</th></tr>${rows.join('')}` : '';
}

function onFrame(msg) {
  const seen = new Set();
  for (const person of msg.people) {
    if (!people.has(person.id)) people.set(person.id, makePerson(person.id));
    drawPerson(people.get(person.id), person);
    seen.add(person.id);
  }
  for (const [id, p] of people) p.group.visible = seen.has(id);
  drawNodes(msg.nodes);
  framesDrawn += 1;
  const label = frameCount > 0 ? `${msg.frame} / ${firstFrame + frameCount - 1}` : `${msg.frame}`;
  document.getElementById('summary').textContent = `frame ${label}, ${seen.size} people`;
  document.getElementById('frame-label').textContent = label;
  document.body.dataset.people = seen.size;
  document.body.dataset.frame = msg.frame;
  document.body.dataset.framesDrawn = framesDrawn;
  document.title = `people=${seen.size} frame=${msg.frame} drawn=${framesDrawn}`;
  if (frameCount > 0 && msg.frame === requested) {
    document.getElementById('slider').value = msg.frame;
    requested = -1;
    if (playing) setTimeout(() => { if (playing && requested < 0) request(next(msg.frame)); }, 1000 / fps);
  }
}

socket.addEventListener('message', (event) => {
  const msg = JSON.parse(event.data);
  if (msg.type === 'scene') onScene(msg);
  else if (msg.type === 'frame') onFrame(msg);
});
socket.addEventListener('close', () => { document.getElementById('status').textContent = 'disconnected'; });

renderer.setAnimationLoop(() => {
  controls.update();
  renderer.render(scene, camera);
});
