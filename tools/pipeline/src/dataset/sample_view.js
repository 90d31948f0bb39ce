// The 3-D view of the pages `agpush show --out X.html` writes
// (sample_view.cc; sample_view.h describes the data): one sample, or a sheet
// of samples drawn by one WebGL renderer through scissor viewports, since a
// browser gives a page about 16 WebGL contexts and a sheet has more cells.
// three.js and its OrbitControls are the text of two <script type="text/plain">
// elements, imported through blob URLs: the page works from file:// offline.

const data = JSON.parse(document.getElementById('agpush-data').textContent);
const moduleUrl = (text) => URL.createObjectURL(new Blob([text], { type: 'text/javascript' }));
const threeUrl = moduleUrl(document.getElementById('three-module').textContent);
const THREE = await import(threeUrl);
const orbitText = document.getElementById('three-orbit-controls').textContent;
if (!orbitText.includes("from 'three'")) throw new Error("OrbitControls.js no longer imports from 'three'");
const { OrbitControls } = await import(moduleUrl(orbitText.replace("from 'three'", `from '${threeUrl}'`)));

// The data's colours are sRGB bytes and reach the canvas unchanged, as in the PNG.
THREE.ColorManagement.enabled = false;
const BACKGROUND = new THREE.Color(1, 1, 1);
const GRID = new THREE.Color(0.86, 0.86, 0.86);
const COLOURS = Object.fromEntries(Object.entries(data.colours).map(
  ([name, rgb]) => [name, new THREE.Color(rgb[0] / 255, rgb[1] / 255, rgb[2] / 255)]));
const ARROW_LENGTH = 0.08;   // [m], as in the PNG
const REACH = 0.15;          // [m]: farther fingertip points do not widen the view
const GRID_STEP = 0.05;      // [m]

// base64 of little-endian numbers (every browser's platform is little-endian).
function decode(base64, Type) {
  if (!base64) return new Type(0);
  const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
  return new Type(bytes.buffer);
}

function rampColour(fraction) {
  const ramp = data.ramp, x = Math.min(Math.max(fraction, 0), 1) * (ramp.length - 1);
  const k = Math.min(Math.floor(x), ramp.length - 2), f = x - k;
  return ramp[k].map((c, i) => (c + f * (ramp[k + 1][i] - c)) / 255);
}

function heightColours(xyz, [lo, hi]) {
  const colours = new Float32Array(xyz.length);
  for (let i = 0; i < xyz.length; i += 3) colours.set(rampColour(hi > lo ? (xyz[i + 2] - lo) / (hi - lo) : 1), i);
  return colours;
}

// Rows of `stride` numbers, time first: the last row at or before t (else the first).
const rows = (values, stride) => values.length / stride;
function rowAt(values, stride, t) {
  let i = 0;
  while (i + 1 < rows(values, stride) && values[(i + 1) * stride] <= t) ++i;
  return i;
}
const lastTime = (values, stride) => (values.length ? values[values.length - stride] : 0);

// Row i of the poses (t, x, y, z, qw, qx, qy, qz) as the object's pose in W.
function pose(poses, i) {
  const o = 8 * i;
  const q = new THREE.Quaternion(poses[o + 5], poses[o + 6], poses[o + 7], poses[o + 4]).normalize();
  return new THREE.Matrix4().compose(new THREE.Vector3(poses[o + 1], poses[o + 2], poses[o + 3]), q,
                                     new THREE.Vector3(1, 1, 1));
}

const points = (geometry, material) => new THREE.Points(geometry, material);
// The push, contact and fingertip are drawn over the clouds, as in the PNG:
// the fingertip moves inside the cloud's outline.
function onTop(object) {
  object.traverse((part) => {
    part.renderOrder = 2;
    if (part.material) Object.assign(part.material, { depthTest: false, depthWrite: false });
  });
  return object;
}
const line = (xyz, c) => {
  const geometry = new THREE.BufferGeometry().setAttribute('position', new THREE.BufferAttribute(xyz, 3));
  return new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: c }));
};
const ball = (radius, c) => new THREE.Mesh(new THREE.SphereGeometry(radius, 16, 8),
                                           new THREE.MeshBasicMaterial({ color: c }));

// Columns 1..3 of rows of `stride` numbers as a Float32Array of points.
function positions(values, stride) {
  const xyz = new Float32Array(3 * rows(values, stride));
  for (let i = 0; i < rows(values, stride); ++i) xyz.set(values.subarray(i * stride + 1, i * stride + 4), 3 * i);
  return xyz;
}

// The cloud as seen (by height) and the cloud moved by the pose at t (green,
// under the first where both coincide, as the PNG draws them).
function addClouds(view, sample, size, box) {
  const xyz = decode(sample.cloud, Float32Array);
  const geometry = new THREE.BufferGeometry().setAttribute('position', new THREE.BufferAttribute(xyz, 3));
  geometry.setAttribute('color', new THREE.BufferAttribute(heightColours(xyz, sample.height_range), 3));
  const seen = points(geometry, new THREE.PointsMaterial({ size, sizeAttenuation: false, vertexColors: true }));
  seen.renderOrder = 1;
  view.scene.add(seen);
  box.setFromBufferAttribute(geometry.getAttribute('position'));
  view.centre = box.getCenter(new THREE.Vector3());
  if (rows(view.poses, 8) < 2) return;
  const moved = points(geometry, new THREE.PointsMaterial({ size, sizeAttenuation: false, color: COLOURS.moved }));
  moved.matrixAutoUpdate = false;
  view.scene.add(moved);
  const first = pose(view.poses, 0).invert();
  view.motion = (i) => pose(view.poses, i).multiply(first);
  view.moved = moved;
  const final = geometry.getAttribute('position').clone().applyMatrix4(view.motion(rows(view.poses, 8) - 1));
  box.union(new THREE.Box3().setFromBufferAttribute(final));
}

// The object's path, the fingertip's path and its position at t.
function addPaths(view, box) {
  if (rows(view.poses, 8) >= 2) {
    const path = positions(view.poses, 8);
    view.scene.add(line(path, COLOURS.moved));
    box.union(new THREE.Box3().setFromArray(path));
  }
  if (rows(view.path, 4) < 1) return;
  view.scene.add(onTop(line(positions(view.path, 4), COLOURS.trajectory)));
  view.finger = onTop(ball(0.006, COLOURS.trajectory));
  view.scene.add(view.finger);
  const p = new THREE.Vector3();
  for (let i = 0; i < rows(view.path, 4); ++i) {
    p.fromArray(view.path, 4 * i + 1);
    if (!view.centre || Math.hypot(p.x - view.centre.x, p.y - view.centre.y) <= REACH) box.expandByPoint(p);
  }
}

// The push arrow, 8 cm long, ends at the contact (or, without one, starts
// where the fingertip did), and the contact.
function addPush(view, sample, box) {
  const contact = sample.contact && new THREE.Vector3(...sample.contact);
  if (contact) {
    const dot = onTop(ball(0.004, COLOURS.contact));
    dot.position.copy(contact);
    view.scene.add(dot);
    box.expandByPoint(contact);
  }
  if (!sample.push || Math.hypot(...sample.push) < 1e-9 || (!contact && !rows(view.path, 4))) return;
  const direction = new THREE.Vector3(sample.push[0], sample.push[1], 0).normalize();
  const start = new THREE.Vector3().fromArray(view.path, 1);
  const tip = contact || start.clone().addScaledVector(direction, ARROW_LENGTH);
  const tail = tip.clone().addScaledVector(direction, -ARROW_LENGTH);
  view.scene.add(onTop(new THREE.ArrowHelper(direction, tail, ARROW_LENGTH, COLOURS.push, 0.02, 0.012)));
}

// A 5 cm grid on the table (z = 0), its lines at multiples of 5 cm in W.
function addGrid(view, sphere) {
  const size = Math.max(0.4, 0.1 * Math.ceil((2.2 * sphere.radius) / 0.1));
  const grid = new THREE.GridHelper(size, Math.round(size / GRID_STEP), GRID, GRID);
  grid.rotation.x = Math.PI / 2;
  const snap = (v) => Math.round(v / GRID_STEP) * GRID_STEP;
  grid.position.set(snap(sphere.center.x), snap(sphere.center.y), 0);
  view.scene.add(grid);
}

// What one sample draws, and setTime(t) to move it to time t [s].
function sampleView(sample, pointSize) {
  const view = {
    scene: new THREE.Scene(), sample,
    poses: decode(sample.poses, Float64Array), path: decode(sample.trajectory, Float64Array),
  };
  view.end = Math.max(lastTime(view.poses, 8), lastTime(view.path, 4), 0);
  const box = new THREE.Box3();
  if (sample.cloud) addClouds(view, sample, pointSize, box);
  addPaths(view, box);
  addPush(view, sample, box);
  if (box.isEmpty()) box.expandByPoint(new THREE.Vector3(0, 0, 0));
  view.sphere = box.getBoundingSphere(new THREE.Sphere());
  view.sphere.radius = Math.max(view.sphere.radius, 0.05);
  addGrid(view, view.sphere);
  view.setTime = (t) => {
    if (view.moved) {
      view.moved.matrix.copy(view.motion(rowAt(view.poses, 8, t)));
      view.moved.matrixWorldNeedsUpdate = true;
    }
    if (view.finger) view.finger.position.fromArray(view.path, 4 * rowAt(view.path, 4, t) + 1);
  };
  return view;
}

// Where the camera looks from, on the table: halfway between the recorded
// sensor's side and the push's side (on the sensor's half), so that the
// object's motion along the push shows.
function viewAzimuth(sample, center) {
  const sensor = sample.sensor ? new THREE.Vector2(sample.sensor[0] - center.x, sample.sensor[1] - center.y)
                               : new THREE.Vector2(0, -1);
  sensor.normalize();
  if (sample.push && Math.hypot(...sample.push) > 1e-9) {
    const side = new THREE.Vector2(sample.push[1], -sample.push[0]).normalize();
    if (side.dot(sensor) < 0) side.negate();
    sensor.add(side);
  }
  return Math.atan2(sensor.y, sensor.x);
}

// A camera 35° above the table (viewAzimuth) that shows the whole view;
// OrbitControls turn it about the view's centre.
function aimCamera(camera, controls, view, aspect) {
  const { center, radius } = view.sphere;
  const azimuth = viewAzimuth(view.sample, center), elevation = THREE.MathUtils.degToRad(35);
  const half = THREE.MathUtils.degToRad(camera.fov / 2);
  const distance = (1.1 * radius) / Math.sin(Math.min(half, Math.atan(Math.tan(half) * aspect)));
  camera.position.set(Math.cos(azimuth) * Math.cos(elevation), Math.sin(azimuth) * Math.cos(elevation),
                      Math.sin(elevation)).multiplyScalar(distance).add(center);
  camera.near = distance / 100;
  camera.far = distance * 10;
  camera.aspect = aspect;
  camera.updateProjectionMatrix();
  controls.target.copy(center);
  controls.update();
}

function newCamera(element, aspect) {
  const camera = new THREE.PerspectiveCamera(40, aspect, 0.01, 10);
  camera.up.set(0, 0, 1);  // W is z-up; OrbitControls read `up` when made
  return { camera, controls: new OrbitControls(camera, element) };
}

function markRendered() {
  document.body.dataset.rendered = String(Number(document.body.dataset.rendered || 0) + 1);
}

// The slider and #t=<seconds> in the address: read at load (none: the end)
// and on hashchange, written as the slider moves; ▶ plays to the end.
function timeControl(end, onTime) {
  const slider = document.getElementById('time'), text = document.getElementById('time-text');
  const play = document.getElementById('play');
  // A whole number of the slider's 1 ms steps, so that the end is on the slider.
  const max = Math.ceil(end * 1000) / 1000;
  slider.max = String(max);
  const show = (t) => {
    slider.value = String(t);
    const value = Number(slider.value);
    text.value = `t = ${value.toFixed(3)} s of ${max.toFixed(3)} s`;
    onTime(value);
  };
  const write = (t) => history.replaceState(null, '', `#t=${t.toFixed(3)}`);
  const fromHash = () => {
    const match = /(?:^#|&)t=([^&]*)/.exec(location.hash);
    const t = match ? Number(match[1]) : NaN;
    return Number.isFinite(t) ? Math.min(Math.max(t, 0), max) : max;
  };
  slider.addEventListener('input', () => { write(Number(slider.value)); show(Number(slider.value)); });
  window.addEventListener('hashchange', () => show(fromHash()));
  let playing = 0;
  play.addEventListener('click', () => {
    cancelAnimationFrame(playing);
    const from = Number(slider.value) >= max ? 0 : Number(slider.value), start = performance.now();
    const step = (now) => {
      const t = Math.min(from + (now - start) / 1000, max);
      write(t);
      show(t);
      playing = t < max ? requestAnimationFrame(step) : 0;
    };
    playing = requestAnimationFrame(step);
  });
  show(fromHash());
}

function newRenderer(canvas) {
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
  renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setClearColor(BACKGROUND);
  return renderer;
}

function showSample() {
  const holder = document.getElementById('view');
  const renderer = newRenderer();
  holder.appendChild(renderer.domElement);
  const view = sampleView(data.samples[0], 3);
  const { camera, controls } = newCamera(renderer.domElement, 1);
  const render = () => {
    const width = holder.clientWidth, height = holder.clientHeight;
    renderer.setSize(width, height);
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
    renderer.render(view.scene, camera);
    markRendered();
  };
  aimCamera(camera, controls, view, holder.clientWidth / holder.clientHeight);
  controls.addEventListener('change', render);
  window.addEventListener('resize', render);
  timeControl(view.end, (t) => { view.setTime(t); render(); });
}

// Every cell of the sheet in one canvas behind the page: each cell's
// viewport and scissor are where its element is on the screen.
function showSheet() {
  const canvas = document.getElementById('sheet-canvas');
  const renderer = newRenderer(canvas);
  const cells = [...document.querySelectorAll('.cell-view')].map((element) => {
    const view = sampleView(data.samples[Number(element.dataset.sample)], 2);
    const { camera, controls } = newCamera(element, 1);
    controls.enableZoom = false;  // the wheel scrolls the page
    controls.enablePan = false;
    aimCamera(camera, controls, view, 1);
    return { element, view, camera, controls };
  });
  const render = () => {
    const width = canvas.clientWidth, height = canvas.clientHeight;
    renderer.setSize(width, height, false);
    renderer.setScissorTest(false);
    renderer.clear();
    renderer.setScissorTest(true);
    for (const { element, view, camera } of cells) {
      const r = element.getBoundingClientRect();
      if (r.bottom < 0 || r.top > height || r.right < 0 || r.left > width) continue;
      renderer.setViewport(r.left, height - r.bottom, r.width, r.height);
      renderer.setScissor(r.left, height - r.bottom, r.width, r.height);
      renderer.render(view.scene, camera);
    }
    markRendered();
  };
  let pending = 0;
  const later = () => { pending = pending || requestAnimationFrame(() => { pending = 0; render(); }); };
  for (const { controls } of cells) controls.addEventListener('change', later);
  window.addEventListener('scroll', later);
  window.addEventListener('resize', later);
  const end = Math.max(0, ...cells.map(({ view }) => view.end));
  timeControl(end, (t) => { for (const { view } of cells) view.setTime(t); render(); });
}

try {
  if (data.kind === 'sheet') showSheet(); else showSample();
} catch (error) {
  document.getElementById('message').textContent = `This page could not draw its 3-D view: ${error.message}`;
  throw error;
}
