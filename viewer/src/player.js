// The 3D half of the viewer: a three.js scene holding the glTF, its
// animation clips driven to a time the player sets, and two cameras (the
// file's own and a free orbit camera framed on the whole run).
import {
  AmbientLight,
  AnimationMixer,
  Box3,
  Color,
  DirectionalLight,
  PerspectiveCamera,
  Scene,
  Vector3,
  WebGLRenderer,
} from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

export const BACKGROUND = 0xeef0f4;

/// Parses the glTF JSON text; resolves to GLTFLoader's result.
export function parseGltf(text) {
  return new Promise((resolve, reject) => {
    new GLTFLoader().parse(text, '', resolve, (error) =>
      reject(error instanceof Error ? error : new Error(String(error))),
    );
  });
}

export class Player {
  /// \p container receives the canvas; \p gltf is GLTFLoader's result.
  constructor(container, gltf) {
    this.container = container;
    // The test reads the picture back from the canvas, after the frame was
    // presented: keep the drawing buffer.
    this.renderer = new WebGLRenderer({
      antialias: true,
      preserveDrawingBuffer: true,
    });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    container.appendChild(this.renderer.domElement);

    this.scene = new Scene();
    this.scene.background = new Color(BACKGROUND);
    // Lights of our own, so that a file without any still looks solid.
    this.scene.add(new AmbientLight(0xffffff, 1.2));
    const sun = new DirectionalLight(0xffffff, 2.0);
    sun.position.set(3, 10, 6);
    this.scene.add(sun);
    this.scene.add(gltf.scene);

    this.mixer = new AnimationMixer(gltf.scene);
    this.actions = gltf.animations.map((clip) => {
      const action = this.mixer.clipAction(clip);
      action.play();
      return action;
    });
    this.duration = Math.max(0, ...gltf.animations.map((c) => c.duration));
    this.time = 0;
    this.setTime(0);

    // The file's camera, when it has one: it is a node of the scene, so the
    // animation moves it too.
    this.fileCamera = gltf.cameras.find((c) => c.isPerspectiveCamera) ?? null;
    this.orbitCamera = new PerspectiveCamera(45, 1, 0.01, 1000);
    this.controls = new OrbitControls(
      this.orbitCamera,
      this.renderer.domElement,
    );
    this.controls.addEventListener('change', () => this.render());
    this.frameOrbitCamera();
    this.useFileCamera = this.fileCamera !== null;
    this.controls.enabled = !this.useFileCamera;

    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  get hasFileCamera() {
    return this.fileCamera !== null;
  }

  /// Shows the scene at time \p t (clamped to [0, duration]).
  setTime(t) {
    this.time = Math.min(Math.max(t, 0), this.duration);
    // Scrubbing goes back as well as forward: set every action's time and
    // apply it with a zero step, which evaluates the clips at that time
    // without the mixer's looping or clamping.
    for (const action of this.actions) action.time = this.time;
    this.mixer.update(0);
  }

  /// Between the file's camera and the orbit camera.
  toggleCamera() {
    this.useFileCamera = this.hasFileCamera && !this.useFileCamera;
    this.controls.enabled = !this.useFileCamera;
    this.resize();
  }

  /// Points the orbit camera at the bounding box of the scene over the whole
  /// run (sampled at a few times), from the front, a little above.
  frameOrbitCamera() {
    const box = new Box3();
    const samples = this.duration > 0 ? 16 : 0;
    for (let i = 0; i <= samples; ++i) {
      this.setTime((this.duration * i) / Math.max(samples, 1));
      box.union(new Box3().setFromObject(this.scene));
    }
    this.setTime(0);
    const center = box.isEmpty() ? new Vector3() : box.getCenter(new Vector3());
    const radius = box.isEmpty()
      ? 1
      : Math.max(box.getSize(new Vector3()).length() / 2, 1e-3);
    const distance = radius / Math.sin((this.orbitCamera.fov * Math.PI) / 360);
    this.orbitCamera.position
      .copy(center)
      .add(new Vector3(0.35, 0.45, 1).normalize().multiplyScalar(distance));
    this.orbitCamera.near = distance / 100;
    this.orbitCamera.far = distance * 100;
    this.controls.target.copy(center);
    this.controls.update();
  }

  get camera() {
    return this.useFileCamera ? this.fileCamera : this.orbitCamera;
  }

  resize() {
    const { clientWidth: width, clientHeight: height } = this.container;
    if (width === 0 || height === 0) return;
    this.renderer.setSize(width, height, false);
    // Both cameras keep their vertical field of view and take the canvas's
    // aspect, so the picture is never stretched.
    for (const camera of [this.fileCamera, this.orbitCamera]) {
      if (!camera) continue;
      camera.aspect = width / height;
      camera.updateProjectionMatrix();
    }
    this.render();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }
}
