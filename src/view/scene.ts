/**
 * The three.js scene: the barge at its true dimensions and draft (red bottom up to the design
 * waterline, topsides, deck, a white waterline and a yellow bow arrow), the sea surface evaluated
 * on the GPU from the physics' own Sea components, the seabed at the scenario depth, anchors and
 * the mooring lines drawn from the mooring solver's profiles at the drawn pose, coloured by
 * tension / MBL. All NED -> three.js conversion goes through frames.ts.
 */
import {
  BoxGeometry, BufferAttribute, BufferGeometry, Color, ConeGeometry, DataTexture, DirectionalLight, DoubleSide,
  EdgesGeometry, Float32BufferAttribute, FloatType, Fog, GridHelper, Group, HemisphereLight, Line, LineBasicMaterial,
  LineLoop, LineSegments, Mesh, MeshBasicMaterial, MeshLambertMaterial, type Object3D, PerspectiveCamera, Quaternion,
  Raycaster, RGBAFormat, Scene, ShaderMaterial, Vector2, Vector3, WebGLRenderer, type Material,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { MooringSystem } from '../physics/mooring/system.ts';
import { Sea } from '../physics/waves/sea.ts';
import { layerWeight, layeredElevation, type SeaLayer } from '../physics/waves/blend.ts';
import type { HullInfo, MooringData, ParticularsInfo, SeaData, SeaLayerData, ViewData } from '../worker/protocol.ts';
import { meshHullParts } from './hullMesh.ts';
import { localToBody, nedToThree, poseToThree } from './frames.ts';

/** How far behind the first surface a ray may find a line and still pick it (m): pick(). */
const LINE_PICK_DEPTH_M = 1.5;

const DEG = Math.PI / 180;
const LINE_POINTS = 96;
/** Sea grid span (m) and the share of it drawn at the fine central spacing. */
const SEA_SIZE = 2400;
const SEA_ALPHA = 0.08;
/** Spacing of the grid drawn on the sea (m): a few lines along the 42 m barge. */
const SEA_GRID_STEP_M = 5;

/** Whether WebGL would run on a CPU rasteriser (renderer string of a throw-away context). */
function softwareRenderer(): boolean {
  try {
    const gl = document.createElement('canvas').getContext('webgl2');
    if (!gl) return false;
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
    gl.getExtension('WEBGL_lose_context')?.loseContext();
    return /swiftshader|llvmpipe|softpipe|software|basic render/i.test(name);
  } catch {
    return false;
  }
}

function maxPixelRatio(): number { return Math.min(window.devicePixelRatio || 1, 2); }
const SKY = new Color(0xbfd4e6);

const SEA_VERTEX = /* glsl */ `
uniform sampler2D uComp;
uniform int uCount;
uniform float uRamp;
attribute float aCell;
varying vec3 vNormalW;
varying vec3 vWorld;
varying float vH;
void main() {
  vec4 wp = modelMatrix * vec4(position, 1.0);
  // Earth coordinates (NED) of this vertex: north = -three.z, east = three.x.
  float xn = -wp.z;
  float ye = wp.x;
  float kmax = 3.14159265 / max(aCell, 0.01);
  float h = 0.0, gx = 0.0, gy = 0.0;
  for (int i = 0; i < uCount; i++) {
    vec4 c = texelFetch(uComp, ivec2(i, 0), 0);   // amplitude, k, cos(dir), sin(dir)
    if (c.y > kmax) continue;                        // shorter than two grid cells here: skip (drawing only)
    float th = texelFetch(uComp, ivec2(i, 1), 0).x - c.y * (xn * c.z + ye * c.w);
    h += c.x * cos(th);
    float s = c.x * c.y * sin(th);
    gx += s * c.z;
    gy += s * c.w;
  }
  h *= uRamp; gx *= uRamp; gy *= uRamp;
  vNormalW = normalize(vec3(-gy, 1.0, gx));
  wp.y += h;
  vH = h;
  vWorld = wp.xyz;
  gl_Position = projectionMatrix * viewMatrix * wp;
}`;

const SEA_FRAGMENT = /* glsl */ `
uniform vec3 uSun;
uniform vec3 uDeep;
uniform vec3 uSky;
uniform float uOpacity;
uniform vec3 uFogColor;
uniform float uFogNear;
uniform float uFogFar;
uniform float uHeightScale;
uniform float uGrid;
uniform float uGridStep;
varying vec3 vNormalW;
varying vec3 vWorld;
varying float vH;
void main() {
  vec3 n = normalize(vNormalW);
  vec3 v = normalize(cameraPosition - vWorld);
  if (dot(n, v) < 0.0) n = -n;
  float fres = pow(1.0 - max(dot(n, v), 0.0), 3.0);
  float diff = max(dot(n, uSun), 0.0);
  vec3 col = mix(uDeep * (0.35 + 0.65 * diff), uSky, 0.08 + 0.7 * fres);
  // Crests lighter, troughs darker, scaled to the sea's own height (uHeightScale = 1 / its
  // amplitude), so a 0.5 m swell reads as well as a 3 m sea.
  col *= 1.0 + 0.3 * clamp(vH * uHeightScale, -1.2, 1.2);
  vec3 hv = normalize(uSun + v);
  col += vec3(0.6) * pow(max(dot(n, hv), 0.0), 60.0);
  float dist = length(cameraPosition - vWorld);
  if (uGrid > 0.5) {
    // A grid fixed to the earth (uGridStep apart) on the moving surface: the waves' shape and
    // travel show in its lines. Anti-aliased with the screen-space derivative, faded with distance.
    // Where the lines come closer than a few pixels they fade out (no moire in the distance).
    vec2 g = vWorld.xz / uGridStep;
    vec2 fw = max(fwidth(g), vec2(1e-4));
    vec2 d = abs(fract(g - 0.5) - 0.5) / fw;
    float line = 1.0 - min(min(d.x, d.y), 1.0);
    float dense = smoothstep(0.12, 0.3, max(fw.x, fw.y));
    col = mix(col, vec3(0.93, 0.97, 1.0), 0.4 * line * (1.0 - dense) * (1.0 - smoothstep(150.0, 700.0, dist)));
  }
  float f = smoothstep(uFogNear, uFogFar, dist);
  gl_FragColor = vec4(mix(col, uFogColor, f), mix(uOpacity, 1.0, f));
}`;

export type Pick =
  | { readonly kind: 'hull'; readonly body: readonly [number, number, number] }
  /** A body or connection of a system (view/systemView.ts tags its objects with userData.systemPick). */
  | { readonly kind: 'system'; readonly pick: { readonly kind: 'body' | 'connection'; readonly index: number } }
  | { readonly kind: 'line'; readonly index: number };

/** The pose and line state the scene draws at one instant. */
export interface DrawState {
  readonly t: number;
  /** eta: NED position (m) and zyx Euler angles (rad). */
  readonly eta: Float64Array;
  /** Per line: tension/MBL (NaN when unknown) and whether it parted. */
  readonly utilisation: Float64Array;
  readonly parted: Uint8Array;
}

export class SeakeepScene {
  readonly renderer: WebGLRenderer;
  readonly camera: PerspectiveCamera;
  readonly controls: OrbitControls;
  readonly scene = new Scene();
  follow = true;
  /** WebGL runs on a software rasteriser (no GPU): the quality controller starts lower. */
  readonly software: boolean;
  /** Set after a call to draw(): how many frames were rendered. */
  frames = 0;
  /** Main-thread time of the last renderer.render call (ms). */
  lastRenderMs = 0;

  private readonly hull = new Group();
  private readonly hullPickables: Object3D[] = [];
  /** More objects a click may hit (a system's bodies and connections: view/systemView.ts). */
  extraPickables: () => Object3D[] = () => [];
  private readonly lineGroup = new Group();
  private lines: { line: Line; positions: Float32Array; material: LineBasicMaterial }[] = [];
  private readonly anchors = new Group();
  private readonly seabed = new Group();
  private readonly seaMesh: Mesh;
  private seaSegments = 200;
  private readonly seaMaterial: ShaderMaterial;
  private seaTexture: DataTexture;
  private seaData: Float32Array;
  /** The seas drawn, each with its cross-fade weight (one layer outside a live blend). */
  private layers: SeaLayer[] = [];
  /** Every seaStride-th component of each layer is drawn (1 unless the layers hold more than MAX_DRAWN_SEA_COMPONENTS). */
  private seaStride = 1;
  private seaCount = 0;
  private mooring: MooringSystem | null = null;
  private mooringData: MooringData | null = null;
  private readonly state12 = new Float64Array(12);
  private readonly profile = new Float64Array(3 * LINE_POINTS);
  private readonly tmpV = new Vector3();
  private readonly tmpQ = new Quaternion();
  private readonly lastTarget = new Vector3();
  private readonly raycaster = new Raycaster();
  /**
   * The hull's, anchors' and seabed's materials, made once and kept for every run: a new run or a
   * live rebuild disposed them and made new ones, and three.js frees a shader program with its last
   * material, so the next frame compiled the programs again (a synchronous compile of hundreds of ms
   * on a software rasteriser, after every Stop, Reset, new scenario and live draft change).
   */
  private readonly mat = {
    bottom: new MeshLambertMaterial({ color: 0x9b2a22 }), side: new MeshLambertMaterial({ color: 0x33475b }),
    deck: new MeshLambertMaterial({ color: 0xc9c2a8 }), edges: new LineBasicMaterial({ color: 0x111820 }),
    waterline: new LineBasicMaterial({ color: 0xffffff }), bow: new MeshBasicMaterial({ color: 0xf2c200, side: DoubleSide }),
    fairlead: new MeshBasicMaterial({ color: 0x222222 }), anchor: new MeshLambertMaterial({ color: 0x444444 }),
    seabed: new MeshLambertMaterial({ color: 0x8a7d5c }), grid: new LineBasicMaterial({ vertexColors: true, toneMapped: false }),
  };
  private readonly shared: ReadonlySet<Material> = new Set<Material>(Object.values(this.mat));
  private waterDepth = 40;
  /** The drawn hull's box (m): length, breadth, draft and freeboard. */
  private hullBox = { L: 42, B: 8, T: 3, free: 1 };

  constructor(private readonly container: HTMLElement) {
    // Multisampling is the largest per-pixel cost of a software rasteriser (SwiftShader, llvmpipe): off there.
    this.software = softwareRenderer();
    this.renderer = new WebGLRenderer({ antialias: !this.software, powerPreference: 'high-performance' });
    this.pixelRatio = maxPixelRatio();
    this.renderer.setClearColor(SKY);
    container.appendChild(this.renderer.domElement);
    this.camera = new PerspectiveCamera(45, 1, 0.3, 8000);
    this.camera.position.set(55, 28, 62);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(0, 0, 0);
    this.controls.maxPolarAngle = Math.PI * 0.98;
    this.controls.update();
    this.scene.background = SKY;
    this.scene.fog = new Fog(SKY, 400, 2500);
    this.scene.add(new HemisphereLight(0xdfefff, 0x3a3020, 1.4));
    const sun = new DirectionalLight(0xffffff, 1.8);
    sun.position.set(-200, 300, 120);
    this.scene.add(sun);
    this.scene.add(this.hull, this.lineGroup, this.anchors, this.seabed);
    this.raycaster.params.Line = { threshold: 1.5 };

    this.seaData = new Float32Array(8);
    this.seaTexture = this.makeSeaTexture(1);
    this.seaMaterial = new ShaderMaterial({
      vertexShader: SEA_VERTEX, fragmentShader: SEA_FRAGMENT, transparent: true, side: DoubleSide, depthWrite: false,
      uniforms: {
        uComp: { value: this.seaTexture }, uCount: { value: 0 }, uRamp: { value: 0 },
        uSun: { value: sun.position.clone().normalize() }, uDeep: { value: new Color(0x1f6f9a) },
        uSky: { value: new Color(0xcfe3f2) }, uOpacity: { value: 0.82 }, uFogColor: { value: SKY },
        uFogNear: { value: 400 }, uFogFar: { value: 2500 },
        uHeightScale: { value: 1 }, uGrid: { value: 1 }, uGridStep: { value: SEA_GRID_STEP_M },
      },
    });
    this.seaMesh = new Mesh(seaGrid(this.seaSegments, SEA_SIZE, SEA_ALPHA), this.seaMaterial);
    this.seaMesh.frustumCulled = false;
    this.seaMesh.renderOrder = 1;
    this.scene.add(this.seaMesh);
    this.resize();
  }

  /**
   * Render quality (drawing only): the canvas at `pixelScale` x the device pixel ratio, the sea grid
   * with `seaSegments` cells per side.
   */
  setQuality(pixelScale: number, seaSegments: number): void {
    this.pixelRatio = maxPixelRatio() * pixelScale;
    if (seaSegments !== this.seaSegments) {
      this.seaSegments = seaSegments;
      this.seaMesh.geometry.dispose();
      this.seaMesh.geometry = seaGrid(seaSegments, SEA_SIZE, SEA_ALPHA);
      this.packSea();
    }
    this.resize();
  }

  /** Device pixels per CSS pixel the canvas may use (the device's, at most 2). */
  get deviceRatio(): number { return maxPixelRatio(); }

  /** Grid lines on the sea (the panel's 'sea grid lines'): the waves' shape and travel show in them. */
  set seaGrid(on: boolean) { this.seaMaterial.uniforms.uGrid.value = on ? 1 : 0; }
  get seaGrid(): boolean { return this.seaMaterial.uniforms.uGrid.value === 1; }

  /**
   * The hull's box as drawn last, on screen (CSS px from the window's top left; null when part of
   * it is behind the camera): the HUD keeps its log clear of it.
   */
  hullScreenRect(): { left: number; top: number; right: number; bottom: number } | null {
    const r = this.renderer.domElement.getBoundingClientRect();
    const { B, L, T, free } = this.hullBox;
    let left = Infinity, top = Infinity, right = -Infinity, bottom = -Infinity;
    this.hull.updateMatrixWorld();
    for (let i = 0; i < 8; i++) {
      const v = this.tmpV.set(i & 1 ? B / 2 : -B / 2, i & 2 ? free : -T, i & 4 ? L / 2 : -L / 2).applyMatrix4(this.hull.matrixWorld);
      v.applyMatrix4(this.camera.matrixWorldInverse);
      if (v.z >= -this.camera.near) return null;
      v.applyMatrix4(this.camera.projectionMatrix);
      const x = r.left + (v.x + 1) / 2 * r.width, y = r.top + (1 - v.y) / 2 * r.height;
      left = Math.min(left, x); right = Math.max(right, x); top = Math.min(top, y); bottom = Math.max(bottom, y);
    }
    return { left, top, right, bottom };
  }

  /** Page (client) coordinates of a point of the scene, or null behind the camera (tests). */
  screenOf(v: Vector3): { x: number; y: number } | null {
    const r = this.renderer.domElement.getBoundingClientRect();
    const p = this.tmpV.copy(v).applyMatrix4(this.camera.matrixWorldInverse);
    if (p.z >= -this.camera.near) return null;
    p.applyMatrix4(this.camera.projectionMatrix);
    return { x: r.left + (p.x + 1) / 2 * r.width, y: r.top + (1 - p.y) / 2 * r.height };
  }

  /** The drawing buffer's size and the sea grid's cells per side (tests, HUD). */
  qualityState(): { pixelRatio: number; seaSegments: number; width: number; height: number } {
    const c = this.renderer.domElement;
    return { pixelRatio: this.renderer.getPixelRatio(), seaSegments: this.seaSegments, width: c.width, height: c.height };
  }

  resize(): void {
    const w = this.container.clientWidth || 800, h = this.container.clientHeight || 600;
    const ratio = this.pixelRatio;
    // Setting a canvas's size reallocates its drawing buffer even to the same size (tens of ms
    // under a software rasteriser; at start-up it happened four times): only on a change, and
    // size and pixel ratio in one go.
    if (w === this.sized[0] && h === this.sized[1] && ratio === this.sized[2]) return;
    this.sized[0] = w; this.sized[1] = h; this.sized[2] = ratio;
    this.renderer.setDrawingBufferSize(w, h, ratio);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  /** The CSS size and pixel ratio the canvas was last sized for. */
  private readonly sized = [NaN, NaN, NaN];
  /** The drawing buffer's pixels per CSS pixel (device ratio, at most 2, times the quality's scale). */
  private pixelRatio = 1;

  /** Rebuilds the hull, sea, seabed and lines for a new run. */
  setRun(p: ParticularsInfo, waterDepth: number, sea: SeaData | null, mooring: MooringData | null, hull: HullInfo | null = null): void {
    this.waterDepth = waterDepth;
    this.buildHull(p, mooring, hull);
    this.buildSea(sea ? [{ sea, fades: [] }] : []);
    this.buildMooring(mooring);
    this.buildSeabed(mooring);
  }

  /** Redraws what a live change rebuilt (draft, sea layers, lines), keeping the camera. */
  updateView(v: ViewData): void {
    this.waterDepth = v.waterDepth;
    this.buildHull(v.particulars, v.mooring, v.hull);
    this.buildSea(v.seaLayers);
    this.buildMooring(v.mooring);
    this.buildSeabed(v.mooring);
  }

  private buildHull(p: ParticularsInfo, mooring: MooringData | null, hull: HullInfo | null = null): void {
    disposeChildren(this.hull, this.shared);
    this.hullPickables.length = 0;
    const L = p.length, B = p.breadth, T = Math.min(p.draft, p.depth), free = Math.max(p.depth - T, 0.02);
    this.hullBox = { L, B, T, free };
    if (hull && hull.kind !== 'box') {
      // Any other hull is drawn as its mesh at the floating position (the box's mesh is this box).
      const parts = meshHullParts(hull.triangles, hull.wetTriangles);
      this.hull.add(...parts.objects);
      this.hullPickables.push(...parts.surfaces);
      this.addFairleads(mooring);
      return;
    }
    const { bottom: bottomMat, side: sideMat, deck: deckMat } = this.mat;
    // Local axes (frames.ts): x starboard, y up, z aft; the waterline is y = 0.
    const bottom = new Mesh(new BoxGeometry(B, T, L), bottomMat);
    bottom.position.y = -T / 2;
    const top = new Mesh(new BoxGeometry(B, free, L), [sideMat, sideMat, deckMat, bottomMat, sideMat, sideMat]);
    top.position.y = free / 2;
    const edges = new LineSegments(new EdgesGeometry(new BoxGeometry(B, p.depth, L)), this.mat.edges);
    edges.position.y = (free - T) / 2;
    const e = 0.03;
    const wl = new LineLoop(new BufferGeometry().setAttribute('position', new Float32BufferAttribute([
      -B / 2 - e, 0, -L / 2 - e, B / 2 + e, 0, -L / 2 - e, B / 2 + e, 0, L / 2 + e, -B / 2 - e, 0, L / 2 + e], 3)),
    this.mat.waterline);
    const y = free + 0.03, a = Math.min(B * 0.35, L * 0.2);
    const bow = new Mesh(new BufferGeometry().setAttribute('position', new Float32BufferAttribute([
      0, y, -L / 2 + a * 0.2, a * 0.6, y, -L / 2 + a * 1.4, -a * 0.6, y, -L / 2 + a * 1.4], 3)),
    this.mat.bow);
    this.hull.add(bottom, top, edges, wl, bow);
    this.hullPickables.push(bottom, top);
    this.addFairleads(mooring);
  }

  private addFairleads(mooring: MooringData | null): void {
    if (mooring) {
      const g = new BoxGeometry(0.5, 0.5, 0.5), m = this.mat.fairlead;
      for (const line of mooring.lines) {
        const f = new Mesh(g, m);
        nedToThree(line.fairleadBody[0], line.fairleadBody[1], line.fairleadBody[2], f.position);
        this.hull.add(f);
      }
    }
  }

  private makeSeaTexture(n: number): DataTexture {
    this.seaData = new Float32Array(4 * n * 2);
    const tex = new DataTexture(this.seaData, n, 2, RGBAFormat, FloatType);
    tex.needsUpdate = true;
    return tex;
  }

  private buildSea(layers: readonly SeaLayerData[]): void {
    this.layers = layers.filter((l) => l.sea.amplitude.length > 0).map((l) => ({ sea: seaOf(l.sea), fades: l.fades }));
    this.packSea();
  }

  /**
   * The drawn components into the texture. The drawn cost per frame is bounded whatever the
   * scenario (the vertex shader sums every drawn component at every vertex): beyond
   * MAX_DRAWN_SEA_WORK vertex-components, or MAX_DRAWN_SEA_COMPONENTS components, every
   * stride-th component of each layer is drawn (amplitude times sqrt(stride): the same energy).
   */
  private packSea(): void {
    const vertices = (this.seaSegments + 1) * (this.seaSegments + 1);
    this.seaStride = drawnSeaStride(this.layers.map((l) => l.sea.n), vertices);
    let n = 0;
    for (const l of this.layers) n += Math.ceil(l.sea.n / this.seaStride);
    this.seaTexture.dispose();
    this.seaTexture = this.makeSeaTexture(Math.max(n, 1));
    let o = 0;
    for (const { sea: s } of this.layers) {
      for (let i = 0; i < s.n; i += this.seaStride, o++) {
        this.seaData[4 * o] = s.amplitude[i]; this.seaData[4 * o + 1] = s.k[i];
        this.seaData[4 * o + 2] = s.cosDir[i]; this.seaData[4 * o + 3] = s.sinDir[i];
      }
    }
    this.seaCount = n;
    this.seaMaterial.uniforms.uComp.value = this.seaTexture;
    this.seaMaterial.uniforms.uCount.value = n;
    // sqrt(2 sum a^2): a regular wave's amplitude, twice the standard deviation of an irregular sea.
    let a2 = 0;
    for (const { sea: sd } of this.layers) for (let i = 0; i < sd.n; i++) a2 += sd.amplitude[i] * sd.amplitude[i];
    this.seaMaterial.uniforms.uHeightScale.value = 1 / Math.max(Math.sqrt(2 * a2), 0.02);
  }

  private buildMooring(data: MooringData | null): void {
    disposeChildren(this.lineGroup, this.shared);
    disposeChildren(this.anchors, this.shared);
    this.lines = [];
    this.mooringData = data;
    this.mooring = data && data.lines.length ? new MooringSystem({
      id: data.id, warningFraction: data.warningFraction, allowParting: data.allowParting,
      lines: data.lines.map((l) => ({ ...l })),
    }) : null;
    if (!data) return;
    const coneGeo = new ConeGeometry(1.2, 2.5, 10);
    const coneMat = this.mat.anchor;
    for (const l of data.lines) {
      const positions = new Float32Array(3 * LINE_POINTS);
      const geo = new BufferGeometry();
      geo.setAttribute('position', new BufferAttribute(positions, 3));
      const material = new LineBasicMaterial({ color: 0x22cc44 });
      const line = new Line(geo, material);
      line.frustumCulled = false;
      this.lines.push({ line, positions, material });
      this.lineGroup.add(line);
      const anchor = new Mesh(coneGeo, coneMat);
      nedToThree(l.anchorNed[0], l.anchorNed[1], l.anchorNed[2], anchor.position);
      anchor.position.y += 1.25;
      this.anchors.add(anchor);
    }
  }

  private buildSeabed(mooring: MooringData | null): void {
    disposeChildren(this.seabed, this.shared);
    let extent = 2000;
    for (const l of mooring?.lines ?? []) extent = Math.max(extent, 2 * Math.hypot(l.anchorNed[0], l.anchorNed[1]) + 100);
    const d = this.waterDepth;
    if (d > 3000) return;
    const floor = new Mesh(new BoxGeometry(extent, 0.2, extent), this.mat.seabed);
    floor.position.y = -d - 0.1;
    const grid = new GridHelper(extent, Math.round(extent / 20), 0x6d5f40, 0x84744f);
    // Its own new material never drawn: the scene's (vertex colours, the same look) instead.
    (grid.material as Material).dispose();
    grid.material = this.mat.grid;
    grid.position.y = -d + 0.02;
    this.seabed.add(floor, grid);
  }

  /** Mooring system of the drawing (a copy of the physics' lines), solved at the drawn pose. */
  get mooringSystem(): MooringSystem | null { return this.mooring; }
  get mooringInfo(): MooringData | null { return this.mooringData; }
  /** Elevation of the drawn sea (m, up) at earth (x north, y east) and time t: the physics' sea, blends included. */
  elevation(x: number, y: number, t: number): number { return layeredElevation(this.layers, x, y, t); }
  get hasSea(): boolean { return this.layers.length > 0; }
  /** The drawn sea's size (tests): layers, components summed per vertex, the thinning stride. */
  seaDrawnState(): { layers: number; components: number; stride: number; vertices: number } {
    return { layers: this.layers.length, components: this.seaCount, stride: this.seaStride, vertices: (this.seaSegments + 1) * (this.seaSegments + 1) };
  }

  /** Poses everything for time t and renders. */
  draw(s: DrawState): void {
    const eta = s.eta;
    poseToThree(eta[0], eta[1], eta[2], eta[3], eta[4], eta[5], this.hull.position, this.tmpQ);
    this.hull.quaternion.set(this.tmpQ.x, this.tmpQ.y, this.tmpQ.z, this.tmpQ.w);
    this.updateSea(s.t);
    this.updateLines(s);
    if (this.follow) {
      const p = this.hull.position;
      this.tmpV.set(p.x - this.lastTarget.x, 0, p.z - this.lastTarget.z);
      this.camera.position.add(this.tmpV);
      this.controls.target.add(this.tmpV);
      this.lastTarget.set(p.x, 0, p.z);
    }
    this.controls.update();
    // Keep the sea grid around the view (snapped, so the vertices do not swim).
    const snap = 40;
    this.seaMesh.position.set(Math.round(this.controls.target.x / snap) * snap, 0, Math.round(this.controls.target.z / snap) * snap);
    const r0 = performance.now();
    this.renderer.render(this.scene, this.camera);
    this.lastRenderMs = performance.now() - r0;
    this.frames++;
  }

  private updateSea(t: number): void {
    const u = this.seaMaterial.uniforms;
    if (this.layers.length === 0) { u.uRamp.value = 0; return; }
    const d = this.seaData, TWO_PI = 2 * Math.PI;
    const n = this.seaCount, stride = this.seaStride;
    let o = 0;
    for (const layer of this.layers) {
      const sea = layer.sea;
      // Start-up ramp and live cross-fade weight, per layer, on the amplitudes; a thinned sea
      // keeps its energy (each drawn component stands for `stride` of them).
      const w = layerWeight(layer, t) * sea.ramp(t) * Math.sqrt(stride);
      for (let i = 0; i < sea.n; i += stride, o++) {
        d[4 * o] = sea.amplitude[i] * w;
        // The time phase in double precision, reduced before it goes to float32.
        let ph = (sea.omega[i] * t + sea.phase[i]) % TWO_PI;
        if (ph < 0) ph += TWO_PI;
        d[4 * (n + o)] = ph;
      }
    }
    this.seaTexture.needsUpdate = true;
    u.uRamp.value = 1;
  }

  private updateLines(s: DrawState): void {
    const m = this.mooring, info = this.mooringData;
    if (!m || !info) return;
    const x = this.state12;
    for (let i = 0; i < 6; i++) x[6 + i] = s.eta[i];
    m.update(x);
    const prof = this.profile;
    for (let k = 0; k < this.lines.length; k++) {
      const L = this.lines[k];
      let n: number;
      if (s.parted[k]) {
        n = partedProfile(info.lines[k], s.eta, prof, LINE_POINTS);
        L.material.color.setRGB(0.45, 0.45, 0.45);
      } else {
        n = m.lineProfileNed(k, prof, LINE_POINTS);
        const u = s.utilisation[k];
        if (Number.isFinite(u)) L.material.color.setHSL(0.33 * (1 - Math.min(Math.max(u, 0), 1)), 0.95, 0.5);
      }
      const pos = L.positions, v = this.tmpV;
      for (let i = 0; i < n; i++) {
        nedToThree(prof[3 * i], prof[3 * i + 1], prof[3 * i + 2], v);
        pos[3 * i] = v.x; pos[3 * i + 1] = v.y; pos[3 * i + 2] = v.z;
      }
      const geo = L.line.geometry;
      geo.setDrawRange(0, n);
      (geo.attributes.position as BufferAttribute).needsUpdate = true;
      geo.computeBoundingSphere();
    }
  }

  /** What is under the pointer (canvas pixel coordinates), or null. */
  pick(px: number, py: number): Pick | null {
    const el = this.renderer.domElement, r = el.getBoundingClientRect();
    const ndc = new Vector2(((px - r.left) / r.width) * 2 - 1, -((py - r.top) / r.height) * 2 + 1);
    this.raycaster.setFromCamera(ndc, this.camera);
    const hits = this.raycaster.intersectObjects([...this.hullPickables, ...this.lines.map((l) => l.line), ...this.extraPickables()], false);
    // A line (a mooring line, a hawser, a dynamic line) is a pixel wide: one the ray passes within
    // the raycaster's line threshold of, no more than LINE_PICK_DEPTH_M behind the first surface
    // hit (a hawser lying on the quay it is made fast to), is taken before that surface.
    const nearest = hits[0];
    const hit = nearest ? hits.find((h) => (h.object as Line).isLine === true && h.distance <= nearest.distance + LINE_PICK_DEPTH_M) ?? nearest : undefined;
    if (!hit) return null;
    const tagged = hit.object.userData.systemPick as { kind: 'body' | 'connection'; index: number } | undefined;
    if (tagged) return { kind: 'system', pick: tagged };
    const li = this.lines.findIndex((l) => l.line === hit.object);
    if (li >= 0) return { kind: 'line', index: li };
    const local = this.hull.worldToLocal(hit.point.clone());
    const body = [0, 0, 0];
    localToBody(local.x, local.y, local.z, body);
    return { kind: 'hull', body: [body[0], body[1], body[2]] };
  }

  /** Compass bearing (rad, clockwise from north) of the camera's view direction. */
  viewBearing(): number {
    const d = this.camera.getWorldDirection(this.tmpV);
    // north = -three.z, east = three.x
    return Math.atan2(d.x, -d.z);
  }
}

/** A parted line lies on the seabed from its anchor toward the fairlead's current position. */
function partedProfile(l: MooringData['lines'][number], eta: Float64Array, out: Float64Array, n: number): number {
  const phi = eta[3], th = eta[4], psi = eta[5];
  const cps = Math.cos(psi), sps = Math.sin(psi), cth = Math.cos(th), sth = Math.sin(th), cph = Math.cos(phi), sph = Math.sin(phi);
  const b = l.fairleadBody;
  const fx = eta[0] + cps * cth * b[0] + (-sps * cph + cps * sth * sph) * b[1] + (sps * sph + cps * cph * sth) * b[2];
  const fy = eta[1] + sps * cth * b[0] + (cps * cph + sph * sth * sps) * b[1] + (-cps * sph + sth * sps * cph) * b[2];
  const a = l.anchorNed;
  const dx = fx - a[0], dy = fy - a[1], dist = Math.hypot(dx, dy) || 1;
  const len = Math.min(l.length, dist);
  for (let i = 0; i < n; i++) {
    const s = (len * i) / (n - 1);
    out[3 * i] = a[0] + (dx / dist) * s; out[3 * i + 1] = a[1] + (dy / dist) * s; out[3 * i + 2] = a[2];
  }
  return n;
}

/**
 * The sea grid: (n+1)^2 vertices on y = 0 spanning `size` metres, dense in the middle (about
 * alpha * size / n per cell) and coarse at the edges. aCell is the local cell size, so the shader
 * can skip components too short to draw there.
 */
function seaGrid(n: number, size: number, alpha: number): BufferGeometry {
  const half = size / 2;
  const coord = (u: number) => half * (alpha * u + (1 - alpha) * u * u * u);
  const cell = (u: number) => half * (alpha + 3 * (1 - alpha) * u * u) * (2 / n);
  const pos = new Float32Array((n + 1) * (n + 1) * 3), cells = new Float32Array((n + 1) * (n + 1));
  for (let j = 0; j <= n; j++) {
    const v = -1 + (2 * j) / n;
    for (let i = 0; i <= n; i++) {
      const u = -1 + (2 * i) / n, k = j * (n + 1) + i;
      pos[3 * k] = coord(u); pos[3 * k + 1] = 0; pos[3 * k + 2] = coord(v);
      cells[k] = Math.max(cell(u), cell(v));
    }
  }
  const index: number[] = [];
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      index.push(a, c, b, b, c, d);
    }
  }
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(pos, 3));
  g.setAttribute('aCell', new BufferAttribute(cells, 1));
  g.setIndex(index);
  return g;
}

/** Removes and disposes a group's children: their geometries, and their materials but the scene's own (`keep`). */
function disposeChildren(group: Group, keep: ReadonlySet<Material>): void {
  for (const c of [...group.children]) {
    group.remove(c);
    const o = c as Partial<Mesh>;
    o.geometry?.dispose();
    const m = o.material as Material | Material[] | undefined;
    for (const x of Array.isArray(m) ? m : m ? [m] : []) if (!keep.has(x)) x.dispose();
  }
}

export { DEG };

/**
 * Bounds of the drawn sea per frame (the physics uses every component): at most
 * MAX_DRAWN_SEA_COMPONENTS components summed at a vertex, the default JONSWAP sea's 200, at every
 * quality level, so a frame costs at most what that sea costs on the same grid and each step down
 * of the quality controller lowers the sea's cost with the grid (the bound was MAX_DRAWN_SEA_WORK
 * vertex-components whatever the grid: at the 'low' level of a software rasteriser a 2,000-component
 * sea summed 1,231 components per vertex, a frame of SwiftShader work kept the page's main thread
 * waiting 2 s at its commit, and a Stop or Reset waited with it). A larger total (a 2,000-component
 * sea, live cross-fades) keeps every stride-th component of each layer, amplitude times
 * sqrt(stride), so the drawn sea keeps its energy (Hs).
 */
export const MAX_DRAWN_SEA_COMPONENTS = 200;
/** The bound above on the finest grid (201^2 vertices): vertex-components per frame. */
export const MAX_DRAWN_SEA_WORK = MAX_DRAWN_SEA_COMPONENTS * 201 * 201;

/** The least stride that keeps the drawn components within both bounds, for `vertices` of grid. */
export function drawnSeaStride(layerSizes: readonly number[], vertices: number): number {
  const most = Math.max(1, Math.min(MAX_DRAWN_SEA_COMPONENTS, Math.floor(MAX_DRAWN_SEA_WORK / Math.max(1, vertices))));
  let total = 0;
  for (const n of layerSizes) total += n;
  let stride = Math.max(1, Math.ceil(total / most));
  const drawn = (k: number) => layerSizes.reduce((sum, n) => sum + Math.ceil(n / k), 0);
  while (drawn(stride) > most) stride++;
  return stride;
}

function seaOf(data: SeaData): Sea {
  return new Sea({
    kind: data.kind, amplitude: data.amplitude, omega: data.omega, direction: data.direction, phase: data.phase,
    depth: data.depth, g: data.g, rampDuration: data.rampDuration, characteristics: data.characteristics, derived: { ...data.derived },
  });
}
