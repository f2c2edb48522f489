// The 3D view of a finished job: body, fixture and table, MPs by type, the path by leg kind
// (a cell: by machine), rotations, inaccessible MPs, and the Table 4 panel. Loads everything
// through the API.
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

const COLOURS = {
  surface: 0x1f77b4, trim: 0x2ca02c, hole: 0xd62728, thread: 0x9467bd,
  circular_slot: 0xff7f0e, square_slot: 0x17becf,
};
const LEGS = { approach: 0x2a9d8f, transition: 0x333333, dummy: 0xe76f51 };

async function main() {
  const root = document.getElementById("scene");
  const job = root.dataset.job;
  const api = root.dataset.api;
  const scene = await (await fetch(`${api}/jobs/${job}/scene.json`)).json();
  const summary = await (await fetch(`${api}/jobs/${job}/summary`)).json();

  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setSize(root.clientWidth, root.clientHeight);
  root.appendChild(renderer.domElement);
  const world = new THREE.Scene();
  world.background = new THREE.Color(0xf4f5f7);
  world.add(new THREE.HemisphereLight(0xffffff, 0x888888, 2.5));

  const geom = new THREE.BufferGeometry();
  geom.setAttribute("position", new THREE.Float32BufferAttribute(scene.body.vertices.flat(), 3));
  geom.setIndex(scene.body.faces.flat());
  geom.computeVertexNormals();
  world.add(new THREE.Mesh(geom, new THREE.MeshLambertMaterial({
    color: 0xc8ccd4, side: THREE.DoubleSide, transparent: true, opacity: 0.55 })));
  // the fixture's parts and the table's top, each in its own colour
  const fixture = [];
  for (const part of scene.fixture || []) {
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.Float32BufferAttribute(part.vertices.flat(), 3));
    g.setIndex(part.faces.flat());
    g.computeVertexNormals();
    world.add(new THREE.Mesh(g, new THREE.MeshLambertMaterial({
      color: parseInt(part.colour.slice(1), 16), side: THREE.DoubleSide, transparent: true,
      opacity: 0.8 })));
    fixture.push(`${part.name}:${part.colour}`);
  }

  const dot = new THREE.SphereGeometry(scene.size * 0.0025, 8, 6);
  let drawnMps = 0;
  for (const mp of scene.mps) {
    const m = new THREE.Mesh(dot, new THREE.MeshBasicMaterial({
      color: mp.inaccessible ? 0xff0000 : COLOURS[mp.type] }));
    m.position.set(...mp.position);
    if (mp.inaccessible) m.scale.setScalar(2.5);
    world.add(m);
    drawnMps += 1;
    const n = new THREE.Vector3(...mp.normal).multiplyScalar(scene.size * 0.01);
    const end = new THREE.Vector3(...mp.position).add(n);
    world.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(
      [new THREE.Vector3(...mp.position), end]), new THREE.LineBasicMaterial({ color: 0x555555 })));
  }
  let drawnLegs = 0;
  for (const leg of scene.legs) {
    const g = new THREE.BufferGeometry().setFromPoints(
      [new THREE.Vector3(...leg.from), new THREE.Vector3(...leg.to)]);
    // a cell's machines each draw their path in their own colour
    const colour = leg.colour ? parseInt(leg.colour.slice(1), 16) : LEGS[leg.kind];
    world.add(new THREE.Line(g, new THREE.LineBasicMaterial({ color: colour })));
    drawnLegs += 1;
  }
  const cone = new THREE.ConeGeometry(scene.size * 0.004, scene.size * 0.01, 8);
  for (const r of scene.rotations) {
    const m = new THREE.Mesh(cone, new THREE.MeshBasicMaterial({ color: 0xe377c2 }));
    m.position.set(...r.at);
    world.add(m);
  }

  const camera = new THREE.PerspectiveCamera(40, root.clientWidth / root.clientHeight,
                                             scene.size * 0.001, scene.size * 20);
  const c = scene.centre;
  camera.position.set(c[0] + scene.size * 0.2, c[1] - scene.size * 1.2, c[2] + scene.size * 0.5);
  camera.up.set(0, 0, 1);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.set(...c);
  controls.update();

  const panel = document.getElementById("panel");
  // counts as integers ("51"), times to 0.1 s, as in the summary and the report
  const shown = (metric, v) => metric.startsWith("number of") ? String(Math.round(v)) : v.toFixed(1);
  const table = comparison => comparison.map(r =>
    `<tr><td>${r.metric}</td><td>${shown(r.metric, r.baseline)}</td>` +
    `<td>${shown(r.metric, r.optimised)}</td>` +
    `<td>${r.change_percent.toFixed(1)}%</td></tr>`).join("");
  const head = `<tr><th></th><th>baseline</th><th>optimised</th><th>change</th></tr>`;
  const listed = inaccessible => Object.entries(inaccessible).map(([k, v]) =>
    `<li><b>${k}</b>: ${v}</li>`).join("") || "<li>none</li>";
  if (summary.machines) {  // a cell: the makespan, then each machine in its colour
    const colours = Object.fromEntries(scene.machines.map(m => [m.name, m.colour]));
    panel.innerHTML = `<h2>Cell: makespan ${summary.makespan.toFixed(1)} s</h2>` +
      summary.machines.map(m =>
        `<h3 style="border-left: 8px solid ${colours[m.name] || "#999"}; padding-left: 4px">` +
        `${m.name}: ${m.total_time.toFixed(1)} s, ${m.measured} MPs</h3>` +
        `<table>${head}${table(m.comparison)}</table>` +
        `<h4>Inaccessible</h4><ul>${listed(m.inaccessible)}</ul>`).join("");
  } else {
    panel.innerHTML = `<h2>Table 4</h2><table>${head}${table(summary.comparison)}</table>` +
      `<p>gap ${(100 * summary.gap).toFixed(2)}%</p>` +
      `<h3>Inaccessible</h3><ul>${listed(summary.plan.inaccessible)}</ul>`;
  }

  // the canvas fills its box and follows it when the window (or the panel) is resized
  function fit() {
    const w = Math.max(1, root.clientWidth), h = Math.max(1, root.clientHeight);
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    document.body.dataset.canvas = `${renderer.domElement.width}x${renderer.domElement.height}`;
    document.body.dataset.box = `${w}x${h}`;
    document.body.dataset.window = `${window.innerWidth}x${window.innerHeight}`;
  }
  new ResizeObserver(fit).observe(root);
  window.addEventListener("resize", fit);
  fit();

  function frame() { renderer.render(world, camera); requestAnimationFrame(frame); }
  renderer.render(world, camera);
  requestAnimationFrame(frame);
  document.body.dataset.mps = String(drawnMps);
  document.body.dataset.legs = String(drawnLegs);
  // a cell: which machines' paths were drawn, and in which colours
  document.body.dataset.machines = (scene.machines || []).map(m => `${m.name}:${m.colour}`).join(",");
  document.body.dataset.fixture = fixture.join(",");
  document.body.dataset.ready = "1";
}

main().catch(err => { document.body.dataset.error = String(err); });
