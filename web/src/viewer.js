// The 3D view: Σ_P with each feature's wall and mouth patches as their own meshes (sharing one
// vertex buffer), colored as the paper does (DESIGN.md §10), orbit controls, picking, toggles.
import {
  BufferAttribute,
  BufferGeometry,
  Color,
  DirectionalLight,
  DoubleSide,
  Group,
  HemisphereLight,
  Mesh,
  MeshPhongMaterial,
  PerspectiveCamera,
  Raycaster,
  Scene,
  Sphere,
  Vector2,
  Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

import { float32, int32, uint32 } from './data.js';

function colorOf(rgb) {
  return new Color().setRGB(rgb[0] / 255, rgb[1] / 255, rgb[2] / 255, 'srgb');
}

function wallColor(colors, type) {
  return type === 'tunnel' ? colors.tunnel_wall : type === 'pocket' ? colors.pocket_wall : colors.void_wall;
}
function mouthColor(colors, type) {
  return type === 'tunnel' ? colors.tunnel_mouth : colors.pocket_mouth;
}

// Index arrays per label (label 0: the rest of the surface, k > 0: feature k - 1).
function splitByLabel(indices, labels, count) {
  const sizes = new Uint32Array(count + 1);
  for (let t = 0; t < labels.length; ++t) sizes[labels[t]] += 3;
  const parts = Array.from(sizes, (n) => new Uint32Array(n));
  const fill = new Uint32Array(count + 1);
  for (let t = 0; t < labels.length; ++t) {
    const l = labels[t];
    const p = parts[l];
    let o = fill[l];
    p[o++] = indices[3 * t];
    p[o++] = indices[3 * t + 1];
    p[o++] = indices[3 * t + 2];
    fill[l] = o;
  }
  return parts;
}

export class Viewer {
  constructor(container, data, onPick) {
    this.data = data;
    this.colors = data.colors;
    this.features = data.features.features;
    this.onPick = onPick;
    this.renders = 0;
    this.showMouths = true;
    this.selected = -1;
    this.enabled = this.features.map((f) => !f.noise);

    const canvas = document.createElement('canvas');
    canvas.id = 'viewer-canvas';
    container.append(canvas);
    this.canvas = canvas;
    this.renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(0xffffff, 1);

    this.scene = new Scene();
    this.camera = new PerspectiveCamera(35, 1, 0.1, 1000);
    this.scene.add(new HemisphereLight(0xffffff, 0x606060, 1.6));
    const head = new DirectionalLight(0xffffff, 1.8);
    head.position.set(0.3, 0.5, 1);
    this.camera.add(head);
    this.scene.add(this.camera);

    this.group = new Group();
    this.scene.add(this.group);
    this.buildMeshes();

    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.addEventListener('change', () => this.render());
    this.resetView();
    this.installPicking();
    new ResizeObserver(() => this.resize()).observe(container);
    this.container = container;
    this.resize();
  }

  buildMeshes() {
    const m = this.data.mesh;
    const positions = float32(m.positions);
    const position = new BufferAttribute(positions, 3);
    const n = this.features.length;

    // Smooth normals over the whole surface (walls and the rest together), shared by every part.
    const whole = new BufferGeometry();
    whole.setAttribute('position', position);
    const surfIdx = uint32(m.indices);
    whole.setIndex(new BufferAttribute(surfIdx, 1));
    whole.computeVertexNormals();
    const normal = whole.getAttribute('normal');
    whole.computeBoundingSphere();
    this.center = whole.boundingSphere.center.clone();
    this.radius = Math.max(whole.boundingSphere.radius, 1e-3);
    this.group.position.copy(this.center).multiplyScalar(-1);

    const part = (indexArray, material, userData, flat) => {
      const g = new BufferGeometry();
      g.setAttribute('position', position);
      if (!flat) g.setAttribute('normal', normal);
      g.setIndex(new BufferAttribute(indexArray, 1));
      g.boundingSphere = new Sphere(this.center.clone(), this.radius);
      const mesh = new Mesh(g, material);
      mesh.userData = userData;
      this.group.add(mesh);
      return mesh;
    };
    const material = (rgb, flat) =>
      new MeshPhongMaterial({ color: colorOf(rgb), side: DoubleSide, shininess: 12, flatShading: !!flat });

    const walls = splitByLabel(surfIdx, int32(m.labels), n);
    this.rest = part(walls[0], material(this.colors.rest), { feature: -1 });
    this.walls = [];
    for (let k = 0; k < n; ++k)
      this.walls.push(walls[k + 1].length ? part(walls[k + 1], material(this.colors.rest), { feature: k }) : null);
    const mouths = splitByLabel(uint32(m.mouths.indices), int32(m.mouths.labels), n);
    this.mouths = [];
    for (let k = 0; k < n; ++k) {
      const f = this.features[k];
      this.mouths.push(
        mouths[k + 1].length ? part(mouths[k + 1], material(mouthColor(this.colors, f.type), true), { feature: k, mouth: true }, true) : null,
      );
    }
    for (let k = 0; k < n; ++k) this.applyFeature(k);
  }

  applyFeature(k) {
    const f = this.features[k];
    const on = this.enabled[k];
    const sel = k === this.selected;
    const wall = this.walls[k];
    if (wall) {
      wall.material.color.copy(colorOf(on ? wallColor(this.colors, f.type) : this.colors.rest));
      wall.material.emissive.setRGB(sel ? 0.22 : 0, sel ? 0.22 : 0, sel ? 0.22 : 0);
    }
    const mouth = this.mouths[k];
    if (mouth) {
      mouth.visible = on && this.showMouths;
      mouth.material.emissive.setRGB(sel ? 0.25 : 0, sel ? 0.25 : 0, sel ? 0.25 : 0);
    }
  }

  setEnabled(k, on) {
    this.enabled[k] = on;
    this.applyFeature(k);
    this.render();
  }

  setShowMouths(on) {
    this.showMouths = on;
    for (let k = 0; k < this.features.length; ++k) this.applyFeature(k);
    this.render();
  }

  setOpacity(alpha) {
    const mat = this.rest.material;
    mat.opacity = alpha;
    mat.transparent = alpha < 1;
    mat.depthWrite = alpha >= 1;
    mat.needsUpdate = true;
    this.render();
  }

  select(k) {
    const old = this.selected;
    this.selected = k;
    if (old >= 0) this.applyFeature(old);
    if (k >= 0) this.applyFeature(k);
    this.render();
  }

  // Looks at the feature from outside, along its (first) mouth's normal or from the centroid out.
  focus(k) {
    const f = this.features[k];
    const c = new Vector3(...f.centroid).sub(this.center);
    let dir;
    if (f.mouths.length) dir = new Vector3(...f.mouths[0].normal);
    else dir = c.clone();
    if (dir.lengthSq() < 1e-12) dir.set(0, 0, 1);
    dir.normalize();
    const dist = this.radius * 2.2;
    this.controls.target.copy(c);
    this.camera.position.copy(c).addScaledVector(dir, dist);
    this.camera.near = this.radius * 0.01;
    this.camera.far = this.radius * 20;
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.render();
  }

  // The whole surface, seen obliquely (30° azimuth, 25° elevation from +z) so that faces meeting
  // at an angle shade differently: a head-on view of a box is one flat grey square.
  resetView() {
    const d = this.radius / Math.sin((this.camera.fov * Math.PI) / 360) * 1.05;
    const az = (30 * Math.PI) / 180, el = (25 * Math.PI) / 180;
    this.controls.target.set(0, 0, 0);
    this.camera.position.set(d * Math.cos(el) * Math.sin(az), d * Math.sin(el), d * Math.cos(el) * Math.cos(az));
    this.camera.up.set(0, 1, 0);
    this.camera.near = this.radius * 0.01;
    this.camera.far = d + this.radius * 20;
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.render();
  }

  installPicking() {
    const ray = new Raycaster();
    let down = null;
    this.canvas.addEventListener('pointerdown', (e) => (down = [e.clientX, e.clientY]));
    this.canvas.addEventListener('pointerup', (e) => {
      if (!down || Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4) return;
      const r = this.canvas.getBoundingClientRect();
      const p = new Vector2(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
      ray.setFromCamera(p, this.camera);
      const targets = this.group.children.filter((o) => o.visible);
      const hit = ray.intersectObjects(targets, false)[0];
      this.onPick(hit ? hit.object.userData.feature : -2);
    });
  }

  resize() {
    const w = Math.max(1, this.container.clientWidth);
    const h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
    this.renders++;
  }
}
