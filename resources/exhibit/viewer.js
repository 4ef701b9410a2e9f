// The exhibition package's viewer. Bundled at build time (esbuild, see package.json) into one
// classic script, because a page opened from disk (file://) may neither load ES modules nor
// fetch() a sibling file: the model comes embedded as base64 in model.js
// (window.CICERONE_MODEL_GLB_BASE64).
//
// After the model is shown, <body> carries data-model-loaded="true", data-node-count (nodes in
// the glTF scene) and data-hotspots (U-nodes shown as labels); on failure data-model-error.
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

function base64ToArrayBuffer(b64) {
  const bytes = atob(b64);
  const out = new Uint8Array(bytes.length);
  for (let i = 0; i < bytes.length; ++i) out[i] = bytes.charCodeAt(i);
  return out.buffer;
}

function fail(message) {
  document.body.dataset.modelError = message;
  document.getElementById('status').textContent = message;
}

function showInfo(extras) {
  const panel = document.getElementById('info');
  panel.replaceChildren();
  const h = document.createElement('h2');
  h.textContent = extras.label || '(no label)';
  const category = document.createElement('p');
  category.className = 'category';
  category.textContent = extras.category || '';
  const notes = document.createElement('p');
  notes.textContent = extras.notes || '';
  panel.append(h, category, notes);
  panel.hidden = false;
}

function start() {
  const container = document.getElementById('viewer');
  if (!window.CICERONE_MODEL_GLB_BASE64) return fail('The model (model.js) is missing.');

  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    return fail('This browser cannot show 3D (WebGL is off): ' + e.message);
  }
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setSize(container.clientWidth, container.clientHeight);
  container.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf4f1ea);
  // A low sun from the east-south-east: walls facing different ways get different shades, so
  // the rooms read as rooms even though every wall has the same plain material.
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8070, 1.3));
  const sun = new THREE.DirectionalLight(0xffffff, 2.4);
  sun.position.set(6, 5, 2.5);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(
    45, container.clientWidth / container.clientHeight, 0.05, 2000);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.enableDamping = true;
  controls.maxPolarAngle = Math.PI * 0.49;  // never below the floor

  const hotspots = [];  // { node, element }
  const layer = document.getElementById('hotspots');
  const list = document.getElementById('places');

  new GLTFLoader().parse(base64ToArrayBuffer(window.CICERONE_MODEL_GLB_BASE64), '', (gltf) => {
    scene.add(gltf.scene);
    // Frame the whole model from the south-south-east, high enough to see into the rooms
    // (glTF: y up, map north is -z).
    const box = new THREE.Box3().setFromObject(gltf.scene);
    const centre = box.getCenter(new THREE.Vector3());
    const size = box.getSize(new THREE.Vector3()).length() || 1;
    camera.position.copy(centre).add(new THREE.Vector3(0.3, 0.95, 0.55).multiplyScalar(size));
    camera.near = size / 1000;
    camera.far = size * 20;
    camera.updateProjectionMatrix();
    controls.target.copy(centre);
    controls.update();

    let nodeCount = 0;
    gltf.scene.traverse((object) => {
      if (object !== gltf.scene) ++nodeCount;
      const extras = object.userData || {};
      if (extras.cicerone_type !== 'user_node') return;
      const goTo = () => {
        showInfo(extras);
        controls.target.copy(object.getWorldPosition(new THREE.Vector3()));
        controls.update();
      };
      const element = document.createElement('button');
      element.className = 'hotspot';
      element.textContent = extras.label || object.name;
      element.dataset.node = object.name;
      element.addEventListener('click', goTo);
      layer.appendChild(element);
      hotspots.push({ object, element });
      const item = document.createElement('li');
      const link = document.createElement('button');
      link.textContent = extras.label || object.name;
      link.addEventListener('click', goTo);
      item.appendChild(link);
      list.appendChild(item);
    });
    document.getElementById('status').textContent = '';
    document.body.dataset.nodeCount = String(nodeCount);
    document.body.dataset.hotspots = String(hotspots.length);
    // Set after the first frame is drawn, so a screenshot taken then shows the model.
    requestAnimationFrame(() => requestAnimationFrame(() => {
      document.body.dataset.modelLoaded = 'true';
    }));
  }, (error) => fail('Could not read the model: ' + (error.message || error)));

  const spot = new THREE.Vector3();
  const markerTop = new THREE.Box3();
  function placeHotspots() {
    const w = container.clientWidth, h = container.clientHeight;
    for (const { object, element } of hotspots) {
      markerTop.setFromObject(object);
      // Just above the node's marker.
      spot.setFromMatrixPosition(object.matrixWorld).setY(markerTop.max.y + 0.1).project(camera);
      const visible = spot.z < 1;
      element.style.display = visible ? '' : 'none';
      element.style.left = `${((spot.x + 1) / 2) * w}px`;
      element.style.top = `${((1 - spot.y) / 2) * h}px`;
    }
  }

  window.addEventListener('resize', () => {
    camera.aspect = container.clientWidth / container.clientHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(container.clientWidth, container.clientHeight);
  });
  renderer.setAnimationLoop(() => {
    controls.update();
    renderer.render(scene, camera);
    placeHotspots();
  });
}

window.addEventListener('DOMContentLoaded', start);
