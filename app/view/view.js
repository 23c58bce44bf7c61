// The 3-D page of throwcam view: draws the scene that view.cc wrote into #scene-data with
// three.js (r111, Debian's libjs-three) and its OrbitControls. World frame: +Z up, metres;
// a camera's frame: x right, y down, z forward (as throwcam's and OpenCV's).
(function () {
  'use strict';

  // What the browser test reads: readiness, load time, errors and the scene's objects.
  const page = { ready: false, loadMs: null, errors: [] };
  window.throwcamView = page;
  window.addEventListener('error', function (e) { page.errors.push(String(e.message)); });

  const data = JSON.parse(document.getElementById('scene-data').textContent);
  const COLORS = { study: 0x264653, plan: 0xe76f51, curve: 0x2a9d8f, spread: 0x6c8ea0,
    hidden: 0xd62828, seen: 0x2a9d8f, catchPlane: 0x8d99ae, catchPoint: 0xd62828 };
  // Frames coloured by how many cameras of the chosen set measure the ball.
  const SEEN_COLORS = [0xd62828, 0xf4a261, 0xe9c46a, 0x2a9d8f];
  const SEEN_LABELS = ['0 (lost)', '1', '2', '3 or more'];
  // The sources of a real rig's error budget, as the panels name them.
  const BUDGET_NAMES = { pixel_noise: 'pixel noise', extrinsics: 'extrinsics',
    intrinsics: 'intrinsics', time: 'time', object: 'object' };

  function vec(p) { return new THREE.Vector3(p[0], p[1], p[2]); }
  function rgb(a) { return new THREE.Color(a[0] / 255, a[1] / 255, a[2] / 255); }
  function mm(v) { return v === null || v === undefined ? '–' : (v).toFixed(2); }
  function el(tag, attrs, text) {
    const e = document.createElement(tag);
    for (const k in (attrs || {})) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    return e;
  }

  // --- renderer, camera, controls ------------------------------------------------------
  const viewport = document.getElementById('viewport');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(window.innerWidth, window.innerHeight);
  renderer.setClearColor(0xf4f4f0);
  viewport.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  const eye = new THREE.PerspectiveCamera(45, window.innerWidth / window.innerHeight, 0.02, 300);
  eye.up.set(0, 0, 1);
  const controls = new THREE.OrbitControls(eye, renderer.domElement);
  controls.screenSpacePanning = true;
  scene.add(new THREE.AmbientLight(0xffffff, 0.6));
  const sun = new THREE.DirectionalLight(0xffffff, 0.55);
  sun.position.set(2, -3, 6);
  scene.add(sun);

  let pending = false;
  function draw() {
    if (pending) return;
    pending = true;
    requestAnimationFrame(function () { pending = false; renderer.render(scene, eye); });
  }
  controls.addEventListener('change', draw);
  window.addEventListener('resize', function () {
    eye.aspect = window.innerWidth / window.innerHeight;
    eye.updateProjectionMatrix();
    renderer.setSize(window.innerWidth, window.innerHeight);
    draw();
  });

  // --- the plant ------------------------------------------------------------------------
  const plant = new THREE.Group();
  const hall = new THREE.Group();
  hall.visible = false;
  scene.add(plant, hall);
  const boxes = [];
  data.surfaces.forEach(function (s) {
    if (s.triangles.length === 0) return;
    let g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(s.xyz, 3));
    g.setIndex(s.triangles);
    g = g.toNonIndexed();
    g.computeVertexNormals();
    const walls = s.kind === 'walls';
    const m = new THREE.MeshLambertMaterial({ color: rgb(s.rgb), side: THREE.DoubleSide,
      transparent: walls, opacity: walls ? 0.25 : 1, depthWrite: !walls });
    const mesh = new THREE.Mesh(g, m);
    mesh.name = s.name;
    mesh.userData = { kind: s.kind, name: s.name, simplified: s.simplified };
    (walls ? hall : plant).add(mesh);
    if (s.kind === 'box') boxes.push({ name: s.name, mesh: mesh, center: s.center_m });
  });

  // --- the flight -----------------------------------------------------------------------
  const flight = data.flight;
  const curve = new THREE.Line(new THREE.BufferGeometry().setFromPoints(flight.curve_m.map(vec)),
    new THREE.LineBasicMaterial({ color: COLORS.curve }));
  scene.add(curve);
  // A network's lanes, each in its own colour.
  (data.lanes || []).forEach(function (lane) {
    const color = (lane.rgb[0] << 16) | (lane.rgb[1] << 8) | lane.rgb[2];
    const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(lane.curve_m.map(vec)),
      new THREE.LineBasicMaterial({ color: color, linewidth: 2 }));
    line.name = 'lane ' + lane.name;
    line.userData = { kind: 'lane', name: lane.name };
    scene.add(line);
  });
  const spread = new THREE.Group();
  scene.add(spread);
  const spreadPoints = [];
  flight.throws_m.forEach(function (t) {
    const points = t.map(vec);
    spreadPoints.push.apply(spreadPoints, points);
    spread.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(points),
      new THREE.LineBasicMaterial({ color: COLORS.spread, transparent: true, opacity: 0.25 })));
  });
  if (spreadPoints.length) {
    spread.add(new THREE.Points(new THREE.BufferGeometry().setFromPoints(spreadPoints),
      new THREE.PointsMaterial({ color: COLORS.spread, size: 0.012 })));
  }
  // The ball itself, so that a camera's own view shows it as its image does; a part that is
  // not a sphere as its faces, turned as it flies.
  const frameRadius = Math.max(0.015, data.ball.radius_m);
  let frameGeometry = new THREE.SphereBufferGeometry(frameRadius, 16, 12);
  let partMaterial = null;
  if (data.part) {
    // One vertex per corner of each triangle, coloured by its face (flat shading).
    const p = data.part;
    const positions = [];
    const colours = [];
    for (let t = 0; t < p.triangles.length / 3; ++t) {
      for (let j = 0; j < 3; ++j) {
        const i = p.triangles[3 * t + j];
        positions.push(p.xyz[3 * i], p.xyz[3 * i + 1], p.xyz[3 * i + 2]);
        colours.push(p.triangle_rgb[t][0] / 255, p.triangle_rgb[t][1] / 255, p.triangle_rgb[t][2] / 255);
      }
    }
    frameGeometry = new THREE.BufferGeometry();
    frameGeometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
    frameGeometry.setAttribute('color', new THREE.Float32BufferAttribute(colours, 3));
    frameGeometry.computeVertexNormals();
    partMaterial = new THREE.MeshLambertMaterial({ vertexColors: true, flatShading: true });
  }
  const frames = flight.frames_m.map(function (p, k) {
    // Each frame its own material: it is tinted by how many cameras see it (a part's faces
    // keep their colours under the tint).
    const m = new THREE.Mesh(frameGeometry,
      partMaterial ? partMaterial.clone() : new THREE.MeshLambertMaterial({ color: 0x888888 }));
    if (data.part) {
      const q = data.part.orientations_wxyz[k];
      m.quaternion.set(q[1], q[2], q[3], q[0]);
    }
    m.position.copy(vec(p));
    m.name = 'frame ' + k;
    m.userData = { kind: 'frame', index: k };
    scene.add(m);
    return m;
  });

  // The catch plane (y = catch_plane_y_m) around the catch point, and the point.
  const catchAt = flight.catch_point_m ? vec(flight.catch_point_m)
    : vec(flight.frames_m[flight.frames_m.length - 1]);
  const plane = new THREE.Mesh(new THREE.PlaneBufferGeometry(2.4, 1.6),
    new THREE.MeshBasicMaterial({ color: COLORS.catchPlane, side: THREE.DoubleSide,
      transparent: true, opacity: 0.18, depthWrite: false }));
  plane.rotation.x = Math.PI / 2;
  plane.position.set(catchAt.x, flight.catch_plane_y_m, catchAt.z);
  scene.add(plane);
  if (flight.catch_point_m) {
    const ring = new THREE.Mesh(new THREE.TorusBufferGeometry(0.06, 0.008, 8, 32),
      new THREE.MeshBasicMaterial({ color: COLORS.catchPoint }));
    ring.rotation.x = Math.PI / 2;
    ring.position.copy(catchAt);
    scene.add(ring);
  }

  // --- cameras --------------------------------------------------------------------------
  function label(text, color) {
    const c = document.createElement('canvas');
    c.width = 256; c.height = 64;
    const g = c.getContext('2d');
    g.font = 'bold 36px sans-serif';
    g.fillStyle = '#' + new THREE.Color(color).getHexString();
    g.textAlign = 'center';
    g.textBaseline = 'middle';
    g.fillText(text, 128, 32);
    const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(c),
      depthTest: false, transparent: true }));
    sprite.scale.set(0.4, 0.1, 1);
    return sprite;
  }

  const groups = { study: new THREE.Group(), plan: new THREE.Group() };
  const sightlines = { study: new THREE.Group(), plan: new THREE.Group() };
  scene.add(groups.study, groups.plan, sightlines.study, sightlines.plan);
  const cameras = data.cameras.map(function (c) {
    const color = COLORS[c.group];
    const R = c.world_from_camera;  // rows of the matrix whose columns are x, y, z
    const x = new THREE.Vector3(R[0][0], R[1][0], R[2][0]);
    const y = new THREE.Vector3(R[0][1], R[1][1], R[2][1]);
    const z = new THREE.Vector3(R[0][2], R[1][2], R[2][2]);
    const rig = new THREE.Group();
    rig.name = c.name;
    rig.userData = { kind: 'camera', name: c.name, group: c.group };
    rig.position.copy(vec(c.position_m));
    rig.quaternion.setFromRotationMatrix(new THREE.Matrix4().makeBasis(x, y, z));
    const body = new THREE.Mesh(new THREE.BoxBufferGeometry(0.08, 0.06, 0.1),
      new THREE.MeshLambertMaterial({ color: color }));
    body.position.z = -0.05;
    const lens = new THREE.Mesh(new THREE.CylinderBufferGeometry(0.022, 0.026, 0.04, 16),
      new THREE.MeshLambertMaterial({ color: 0x222222 }));
    lens.rotation.x = Math.PI / 2;
    lens.position.z = 0.02;
    // A larger, invisible target for the mouse.
    const target = new THREE.Mesh(new THREE.SphereBufferGeometry(0.1, 12, 8),
      new THREE.MeshBasicMaterial({ transparent: true, opacity: 0, depthWrite: false }));
    [body, lens, target].forEach(function (m) { m.userData = rig.userData; rig.add(m); });
    const tag = label(c.name, color);
    tag.position.set(0, -0.12, -0.05);
    rig.add(tag);
    const frustum = new THREE.LineSegments(new THREE.BufferGeometry(),
      new THREE.LineBasicMaterial({ color: color }));
    frustum.userData = { kind: 'frustum', name: c.name };
    const far = new THREE.Mesh(new THREE.BufferGeometry(), new THREE.MeshBasicMaterial({
      color: color, transparent: true, opacity: 0.08, side: THREE.DoubleSide, depthWrite: false }));
    groups[c.group].add(rig, frustum, far);
    // Red lines of sight where the plant hides the ball from this camera.
    const hidden = [];
    let hiddenLines = null;
    c.frames.forEach(function (f, k) {
      if (f.hidden && f.pixel) hidden.push(vec(c.position_m), vec(flight.frames_m[k]));
    });
    if (hidden.length) {
      const lines = new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(hidden),
        new THREE.LineBasicMaterial({ color: COLORS.hidden }));
      lines.userData = { kind: 'hidden', name: c.name };
      sightlines[c.group].add(lines);
      hiddenLines = lines;
    }
    return { data: c, rig: rig, frustum: frustum, far: far, x: x, y: y, z: z, target: target,
      hiddenLines: hiddenLines };
  });

  function cutFrusta(distance) {
    document.getElementById('frustum-m').textContent = distance.toFixed(1);
    cameras.forEach(function (cam) {
      const o = vec(cam.data.position_m);
      // Corner rays are unit vectors; cut where the optical axis reaches `distance`.
      const ends = cam.data.corner_rays.map(function (r) {
        const ray = vec(r);
        return o.clone().add(ray.multiplyScalar(distance / ray.dot(cam.z)));
      });
      const segments = [];
      for (let i = 0; i < 4; ++i) segments.push(o, ends[i], ends[i], ends[(i + 1) % 4]);
      cam.frustum.geometry.dispose();
      cam.frustum.geometry = new THREE.BufferGeometry().setFromPoints(segments);
      cam.far.geometry.dispose();
      cam.far.geometry = new THREE.BufferGeometry().setFromPoints(
        [ends[0], ends[1], ends[2], ends[0], ends[2], ends[3]]);
    });
    draw();
  }

  // --- colour the flight by a camera set ------------------------------------------------
  const setSelect = document.getElementById('set');
  data.sets.forEach(function (s) {
    setSelect.appendChild(el('option', { value: s.name },
      s.name + ' (' + s.cameras.join(', ') + ')'));
  });
  if (data.sets.some(function (s) { return s.name === 'plan'; })) setSelect.value = 'plan';
  // Alternative networks (throwcam network's front): one at a time, the first to begin with.
  const networks = data.cameras.filter(function (c) { return c.network; })
    .map(function (c) { return c.network; })
    .filter(function (n, i, all) { return all.indexOf(n) === i; });
  if (networks.length && !data.sets.some(function (s) { return s.name === 'plan'; })) {
    setSelect.value = networks[0];
  }
  // The network on show: the active set when it is one, else the one last shown.
  let shownNetwork = networks.length ? networks[0] : null;
  function showNetwork() {
    if (networks.indexOf(setSelect.value) >= 0) shownNetwork = setSelect.value;
    cameras.forEach(function (cam) {
      if (!cam.data.network) return;
      const on = cam.data.network === shownNetwork;
      cam.rig.visible = on;
      cam.frustum.visible = on;
      cam.far.visible = on;
      if (cam.hiddenLines) cam.hiddenLines.visible = on;
      const b = document.getElementById('view-' + cam.data.name);
      if (b) b.hidden = !on;
    });
  }
  function activeSet() {
    return data.sets.find(function (s) { return s.name === setSelect.value; }) || data.sets[0];
  }
  function colourFrames() {
    const set = activeSet();
    showNetwork();
    frames.forEach(function (m, k) {
      const n = set ? set.frames[k].seen_by.length : 0;
      m.material.color.setHex(SEEN_COLORS[Math.min(n, 3)]);
    });
    const legend = document.getElementById('legend');
    legend.textContent = 'cameras that measure the ball:';
    SEEN_LABELS.forEach(function (text, i) {
      const s = el('span', { class: 'swatch' });
      s.style.background = '#' + new THREE.Color(SEEN_COLORS[i]).getHexString();
      legend.appendChild(s);
      legend.appendChild(document.createTextNode(text));
    });
    if (set) {
      legend.appendChild(el('div', {}, set.name + ': predicted ' + mm(set.total_error_mm) +
        ' mm over the frames it reconstructs, ' + set.lost_frames + ' lost'));
      if (set.error_budget) {
        const b = set.error_budget;
        legend.appendChild(el('div', { class: 'budget' }, 'error budget: ' +
          Object.keys(BUDGET_NAMES).map(function (k) {
            return BUDGET_NAMES[k] + ' ' + mm(b[k].mm) + ' mm (' + (100 * b[k].share).toFixed(0) +
              ' %)';
          }).join(', ')));
      }
    }
    draw();
  }
  setSelect.addEventListener('change', colourFrames);

  // --- views ----------------------------------------------------------------------------
  const box = new THREE.Box3().setFromPoints(flight.frames_m.map(vec));
  data.cameras.forEach(function (c) { box.expandByPoint(vec(c.position_m)); });
  const centre = box.getCenter(new THREE.Vector3());
  const extent = box.getSize(new THREE.Vector3()).length();
  function look(from, at) {
    eye.up.set(0, 0, 1);
    eye.fov = 45;
    eye.updateProjectionMatrix();
    eye.position.copy(from);
    controls.target.copy(at);
    controls.update();
    draw();
  }
  const views = {
    // From above, +y (the throw) up the screen: looking down -Z with a hair of tilt toward -y,
    // since the orbit cannot stand exactly on its pole.
    top: function () { look(centre.clone().add(new THREE.Vector3(0, -0.001, 1.2 * extent)), centre); },
    side: function () { look(centre.clone().add(new THREE.Vector3(0.75 * extent, 0, 0.1 * extent)), centre); },
    behind: function () {
      look(vec(flight.frames_m[0]).add(new THREE.Vector3(0, -0.6 * extent, 0.25 * extent)), centre);
    },
  };
  // A camera's own view: its pose and vertical field of view.
  function cameraView(cam) {
    const c = cam.data;
    const o = vec(c.position_m);
    look(o, o.clone().add(cam.z.clone().multiplyScalar(2)));
    eye.fov = 2 * Math.atan(c.sensor.height_px / (2 * c.sensor.fy_px)) * 180 / Math.PI;
    eye.updateProjectionMatrix();
    // three.js cameras look down -z with +y up: x, -y, -z of the camera's frame.
    eye.quaternion.setFromRotationMatrix(new THREE.Matrix4().makeBasis(
      cam.x, cam.y.clone().negate(), cam.z.clone().negate()));
    draw();
  }
  document.getElementById('view-top').addEventListener('click', views.top);
  document.getElementById('view-side').addEventListener('click', views.side);
  document.getElementById('view-behind').addEventListener('click', views.behind);
  const viewButtons = document.getElementById('camera-views');
  cameras.forEach(function (cam) {
    const b = el('button', { class: cam.data.group, id: 'view-' + cam.data.name,
      title: 'the view of ' + cam.data.name }, cam.data.name);
    b.addEventListener('click', function () { cameraView(cam); });
    viewButtons.appendChild(b);
  });

  // --- toggles --------------------------------------------------------------------------
  function toggle(id, apply) {
    const box = document.getElementById(id);
    box.addEventListener('change', function () { apply(box.checked); draw(); });
    apply(box.checked);
  }
  toggle('show-study', function (on) { groups.study.visible = on; sightlines.study.visible = on && hiddenOn(); });
  toggle('show-plan', function (on) { groups.plan.visible = on; sightlines.plan.visible = on && hiddenOn(); });
  toggle('show-spread', function (on) { spread.visible = on; });
  toggle('show-hall', function (on) { hall.visible = on; });
  function hiddenOn() { return document.getElementById('show-hidden').checked; }
  toggle('show-hidden', function (on) {
    sightlines.study.visible = on && groups.study.visible;
    sightlines.plan.visible = on && groups.plan.visible;
  });
  const slider = document.getElementById('frustum');
  slider.addEventListener('input', function () { cutFrusta(parseFloat(slider.value)); });

  // --- panels ---------------------------------------------------------------------------
  const panel = document.getElementById('panel');
  const body = document.getElementById('panel-body');
  document.getElementById('panel-close').addEventListener('click', function () {
    panel.hidden = true;
    selection.visible = false;
    draw();
  });
  const selection = new THREE.Group();
  scene.add(selection);

  function table(head, rows) {
    const t = el('table');
    const h = el('tr');
    head.forEach(function (x) { h.appendChild(el('th', {}, x)); });
    t.appendChild(h);
    rows.forEach(function (r) {
      const tr = el('tr');
      r.forEach(function (x) {
        const td = el('td', {}, x.text !== undefined ? x.text : x);
        if (x.lost) td.className = 'lost';
        tr.appendChild(td);
      });
      t.appendChild(tr);
    });
    return t;
  }

  // Bars of an error per frame (mm); missing values marked on the axis.
  function bars(values) {
    const ns = 'http://www.w3.org/2000/svg';
    const svg = document.createElementNS(ns, 'svg');
    svg.setAttribute('viewBox', '0 0 ' + (values.length * 10) + ' 60');
    svg.setAttribute('preserveAspectRatio', 'none');
    const top = Math.max.apply(null, values.map(function (v) { return v || 0; }).concat([1e-9]));
    values.forEach(function (v, k) {
      const r = document.createElementNS(ns, 'rect');
      const h = v === null ? 3 : Math.max(1, 56 * v / top);
      r.setAttribute('x', k * 10 + 1);
      r.setAttribute('width', 8);
      r.setAttribute('y', 60 - h);
      r.setAttribute('height', h);
      r.setAttribute('fill', v === null ? '#d62828' : '#2a9d8f');
      svg.appendChild(r);
    });
    return svg;
  }

  // An error budget (the real rig's sources): a table of each source's error alone and its
  // share of the variance.
  function budgetTable(budget) {
    return table(['source', 'alone (mm)', 'share'], Object.keys(BUDGET_NAMES).map(function (k) {
      return [BUDGET_NAMES[k], mm(budget[k].mm), (100 * budget[k].share).toFixed(0) + ' %'];
    }));
  }

  function show(title, parts) {
    body.textContent = '';
    body.appendChild(el('h2', {}, title));
    parts.forEach(function (p) { body.appendChild(typeof p === 'string' ? el('div', {}, p) : p); });
    panel.hidden = false;
    draw();
  }

  // A calibrate-rig run's values of one camera: each value's move and its sigma as declared and
  // as refined, in units a reader knows.
  function calibrationTable(rows) {
    function unit(name) {
      if (name.startsWith('position')) return [1000, 'mm', 3];
      if (name.startsWith('angle')) return [180 / Math.PI, '°', 4];
      if (name === 'focal_scale') return [100, '%', 4];
      if (name === 'clock_s') return [1e6, 'µs', 1];
      if (name === 'clock_rate') return [1e6, 'ppm', 2];
      if (name.endsWith('_px')) return [1, 'px', 3];
      return [1, '', 6];
    }
    return table(['value', 'moved', 'σ declared', 'σ refined', 'determined'], rows.map(function (r) {
      const u = unit(r.value);
      const f = function (v) { return (u[0] * v).toFixed(u[2]) + (u[1] ? ' ' + u[1] : ''); };
      return [r.value, f(r.estimate), f(r.prior_sigma), f(r.sigma), r.determined ? 'yes' : 'no'];
    }));
  }

  function openCamera(name) {
    const cam = cameras.find(function (c) { return c.data.name === name; });
    const c = cam.data;
    const p = c.position_m;
    selection.visible = false;
    const parts = [
      (c.group === 'plan' ? 'planned camera' : "the study's camera") + ' · ' +
        c.sensor.width_px + '×' + c.sensor.height_px + ' px, f = ' + c.sensor.fx_px.toFixed(1) + ' px',
      'position ' + p.map(function (v) { return (1000 * v).toFixed(1); }).join(', ') + ' mm',
      'yaw ' + c.yaw_deg.toFixed(2) + '°, pitch ' + c.pitch_deg.toFixed(2) + '°, roll ' +
        c.roll_deg.toFixed(2) + '°',
      el('h3', {}, 'Predicted error per frame, this camera alone (mm)'),
      bars(c.frames.map(function (f) { return f.error_mm; })),
    ];
    if (c.error_budget) {
      parts.push(el('h3', {}, 'Error budget under the rig, this camera alone (the nominal flight)'));
      parts.push(budgetTable(c.error_budget));
    }
    if (c.calibration) {
      parts.push(el('h3', {}, 'Refined from throws (calibrate-rig): sigma before → after'));
      parts.push(calibrationTable(c.calibration));
    }
    parts.push(
      table(['frame', 'sees', 'error (mm)', 'p(detect)', 'r (px)'], c.frames.map(function (f, k) {
        const what = f.seen ? 'yes' : f.hidden ? 'hidden' + (f.hidden_by ? ' by ' + f.hidden_by : '')
          : f.visibility;
        return [String(k), { text: what, lost: !f.seen }, mm(f.error_mm),
          f.detect_probability.toFixed(2), f.radius_px ? f.radius_px.toFixed(1) : '–'];
      })));
    if (c.image) {
      parts.push(el('h3', {}, 'Its image of frame ' + data.image_frame + ' (rendered)'));
      parts.push(el('img', { src: c.image, alt: c.name + ', frame ' + data.image_frame }));
    }
    const button = el('button', {}, 'view from ' + c.name);
    button.addEventListener('click', function () { cameraView(cam); });
    parts.push(button);
    show(c.name, parts);
    page.panel = { kind: 'camera', name: name };
  }

  function openFrame(k) {
    const p = flight.frames_m[k];
    selection.remove.apply(selection, selection.children.slice());
    const seen = [], hidden = [];
    cameras.forEach(function (cam) {
      if (!cam.rig.parent.visible) return;
      const f = cam.data.frames[k];
      if (f.seen) seen.push(vec(cam.data.position_m), vec(p));
    });
    if (seen.length) {
      selection.add(new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(seen),
        new THREE.LineBasicMaterial({ color: COLORS.seen })));
    }
    selection.visible = true;
    const parts = ['t = ' + flight.t_s[k].toFixed(4) + ' s · ' +
      p.map(function (v) { return (1000 * v).toFixed(1); }).join(', ') + ' mm'];
    data.sets.forEach(function (s) {
      const f = s.frames[k];
      parts.push(el('h3', {}, s.name + ' (' + s.cameras.join(', ') + ')'));
      parts.push(f.error_mm === null ? el('div', { class: 'lost' }, 'not reconstructed: lost')
        : 'predicted error ' + mm(f.error_mm) + ' mm' +
          (f.orientation_deg !== undefined ? ', ' + f.orientation_deg.toFixed(3) + ' deg' : '') +
          ', reconstructed by ' +
          (f.seen_by.join(', ') || 'none') + '; p(lost) ' + f.lost_probability.toFixed(3));
    });
    if (data.observed) {
      const o = data.observed;
      const v = o.mean_error_mm_per_frame[k];
      parts.push(el('h3', {}, 'measured by observe (' + o.sensor + ', ' + o.throws + ' throws, ' +
        o.cameras.join(', ') + ')'));
      parts.push(v === null || v === undefined ? el('div', { class: 'lost' }, 'lost')
        : 'mean error ' + mm(v) + ' mm');
    }
    parts.push(el('h3', {}, 'Each camera'));
    parts.push(table(['camera', 'sees', 'alone (mm)'], cameras.map(function (cam) {
      const f = cam.data.frames[k];
      const what = f.seen ? 'yes' : f.hidden ? 'hidden' + (f.hidden_by ? ' by ' + f.hidden_by : '')
        : f.visibility;
      return [cam.data.name, { text: what, lost: !f.seen }, mm(f.error_mm)];
    })));
    show('Frame ' + k, parts);
    page.panel = { kind: 'frame', index: k };
  }

  // A click (not a drag) picks the nearest camera or frame under the mouse.
  const raycaster = new THREE.Raycaster();
  let down = null;
  renderer.domElement.addEventListener('pointerdown', function (e) { down = [e.clientX, e.clientY]; });
  renderer.domElement.addEventListener('click', function (e) {
    if (down && Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4) return;
    const r = renderer.domElement.getBoundingClientRect();
    const ndc = new THREE.Vector2(((e.clientX - r.left) / r.width) * 2 - 1,
      -((e.clientY - r.top) / r.height) * 2 + 1);
    raycaster.setFromCamera(ndc, eye);
    const pickable = frames.concat(cameras.filter(function (c) { return c.rig.parent.visible && c.rig.visible; })
      .map(function (c) { return c.target; }));
    const hit = raycaster.intersectObjects(pickable, false)[0];
    if (!hit) return;
    if (hit.object.userData.kind === 'camera') openCamera(hit.object.userData.name);
    else openFrame(hit.object.userData.index);
  });

  // --- what the test reads --------------------------------------------------------------
  page.objects = function () {
    scene.updateMatrixWorld(true);
    const world = function (o) { return o.getWorldPosition(new THREE.Vector3()).toArray(); };
    return {
      cameras: cameras.map(function (c) {
        return { name: c.data.name, group: c.data.group, network: c.data.network,
          visible: c.rig.visible, position: world(c.rig) };
      }),
      boxes: boxes.map(function (b) {
        b.mesh.geometry.computeBoundingBox();
        return { name: b.name, center: b.mesh.geometry.boundingBox.getCenter(new THREE.Vector3()).toArray() };
      }),
      frames: frames.map(function (f) { return world(f); }),
      // Each frame's body z axis in the world, as drawn (a part's turns; the ball's: +z).
      frameAxes: frames.map(function (f) {
        return new THREE.Vector3(0, 0, 1).applyQuaternion(f.getWorldQuaternion(new THREE.Quaternion())).toArray();
      }),
      surfaces: data.surfaces.length,
      // The red lines of sight, as drawn: camera, from, to.
      hidden: [].concat.apply([], [sightlines.study, sightlines.plan].map(function (g) {
        return [].concat.apply([], g.children.map(function (lines) {
          const p = lines.geometry.getAttribute('position');
          const out = [];
          for (let i = 0; i + 1 < p.count; i += 2) {
            out.push({ camera: lines.userData.name, from: [p.getX(i), p.getY(i), p.getZ(i)],
              to: [p.getX(i + 1), p.getY(i + 1), p.getZ(i + 1)] });
          }
          return out;
        }));
      })),
    };
  };
  // Where a camera's body or a frame is on the screen (CSS pixels), for a click.
  function screenOf(object) {
    const p = object.getWorldPosition(new THREE.Vector3()).project(eye);
    const r = renderer.domElement.getBoundingClientRect();
    return { x: r.left + (p.x + 1) / 2 * r.width, y: r.top + (1 - p.y) / 2 * r.height,
      inFront: p.z < 1 };
  }
  page.screenOf = function (name) {
    return screenOf(cameras.find(function (x) { return x.data.name === name; }).rig);
  };
  page.screenOfFrame = function (k) { return screenOf(frames[k]); };
  page.selectSet = function (name) {
    setSelect.value = name;
    colourFrames();
  };
  page.view = function (name) {
    if (views[name]) views[name]();
    else cameraView(cameras.find(function (c) { return c.data.name === name; }));
    renderer.render(scene, eye);
  };

  document.getElementById('title').textContent = data.study + ' · ' + data.cameras.length +
    ' cameras · ' + frames.length + ' frames · image frame ' + data.image_frame;
  cutFrusta(parseFloat(slider.value));
  colourFrames();
  views.top();
  renderer.render(scene, eye);
  page.loadMs = performance.now();
  page.ready = true;
})();
