// The three.js scene of bench/peers.py: MeshToonMaterial (3 tones) + OutlineEffect +
// EdgesGeometry creases, the camera and light given by inkmesh. window.frames(k) renders k
// frames, each with a gl.readPixels of the whole canvas, and returns their times in ms.
import * as THREE from 'three';
import { OutlineEffect } from 'three/addons/effects/OutlineEffect.js';

window.setup = async (p) => {
  const canvas = document.createElement('canvas');
  canvas.width = p.size; canvas.height = p.size;
  document.body.appendChild(canvas);
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: p.antialias });
  renderer.setPixelRatio(1);
  renderer.setSize(p.size, p.size, false);
  renderer.setClearColor(0xffffff, 1);
  const positions = new Float32Array(await (await fetch('/mesh/vertices.bin')).arrayBuffer());
  const faces = new Uint32Array(await (await fetch('/mesh/faces.bin')).arrayBuffer());
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  geometry.setIndex(new THREE.BufferAttribute(faces, 1));
  geometry.computeVertexNormals();
  const tones = new THREE.DataTexture(new Uint8Array([70, 150, 255]), 3, 1, THREE.RedFormat);
  tones.minFilter = tones.magFilter = THREE.NearestFilter;
  tones.needsUpdate = true;
  const scene = new THREE.Scene();
  scene.add(new THREE.Mesh(geometry, new THREE.MeshToonMaterial({ color: 0xf0a040, gradientMap: tones })));
  const edges = new THREE.EdgesGeometry(geometry, p.crease_deg);
  scene.add(new THREE.LineSegments(edges, new THREE.LineBasicMaterial({ color: 0x000000 })));
  scene.add(new THREE.AmbientLight(0xffffff, 0.3));
  const light = new THREE.DirectionalLight(0xffffff, 1.0);
  light.position.set(...p.light);
  scene.add(light);
  const camera = new THREE.PerspectiveCamera(p.fov, 1, p.near, p.far);
  camera.position.set(...p.eye);
  camera.up.set(...p.up);
  camera.lookAt(...p.target);
  camera.updateMatrixWorld();
  const effect = new OutlineEffect(renderer, { defaultThickness: 0.003 });
  const gl = renderer.getContext();
  const pixels = new Uint8Array(p.size * p.size * 4);
  const debug = gl.getExtension('WEBGL_debug_renderer_info');
  window.glRenderer = debug ? gl.getParameter(debug.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
  window.frames = (k) => {
    const times = [];
    for (let i = 0; i < k; i++) {
      const t = performance.now();
      effect.render(scene, camera);
      gl.readPixels(0, 0, p.size, p.size, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
      times.push(performance.now() - t);
    }
    return times;
  };
  window.snapshot = () => {
    window.frames(1);
    return Array.from(pixels);
  };
  window.frames(2);  // warm-up: shader compiles, buffer uploads
  return window.glRenderer;
};
window.ready = true;
