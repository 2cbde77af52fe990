"use strict";
// dustagg view: draws the embedded aggregate with WebGL2, one instanced quad per monomer shaded
// as a sphere impostor. Errors go to #errors (and body[data-error]); body[data-ready] is set
// once the first full frame is drawn.
(function () {
  const errors = document.getElementById("errors");
  function fail(message) {
    errors.textContent += message + "\n";
    document.body.dataset.error = "true";
  }
  window.addEventListener("error", (e) => fail("error: " + e.message));
  window.addEventListener("unhandledrejection", (e) => fail("error: " + e.reason));

  function decode(text) {
    const raw = atob(text);
    const bytes = new Uint8Array(raw.length);
    for (let i = 0; i < raw.length; i++) bytes[i] = raw.charCodeAt(i);
    return bytes.buffer;
  }

  const data = JSON.parse(document.getElementById("data").textContent);
  const centres = new Float32Array(decode(data.positions));
  const events = new Uint32Array(decode(data.events));
  // Unequal monomers carry their radii (units of the geometric-mean radius); else all are 1.
  const radii = data.radii ? new Float32Array(decode(data.radii)) : null;
  const shown = data.shown;
  if (shown < data.total) {
    document.getElementById("lod").textContent =
      " (showing an even subset of " + shown + ")";
  }

  const canvas = document.getElementById("view");
  const gl = canvas.getContext("webgl2", { antialias: true, preserveDrawingBuffer: true });
  if (!gl) {
    fail("WebGL2 is not available in this browser; dustagg view needs it");
    return;
  }

  const vertexSource = `#version 300 es
    uniform mat3 u_rotation;
    uniform float u_distance;
    uniform vec2 u_half;
    uniform float u_near;
    uniform float u_far;
    uniform float u_radius;
    uniform float u_max_event;
    uniform int u_mode;
    in vec2 a_corner;
    in vec3 a_centre;
    in uint a_event;
    in float a_radius;
    out vec2 v_uv;
    out vec3 v_color;
    out float v_z;
    out float v_r;
    vec3 ramp(float t) {
      vec3 a = vec3(0.27, 0.00, 0.33), b = vec3(0.23, 0.32, 0.55), c = vec3(0.13, 0.57, 0.55);
      vec3 d = vec3(0.37, 0.79, 0.38), e = vec3(0.99, 0.91, 0.14);
      t = clamp(t, 0.0, 1.0) * 4.0;
      if (t < 1.0) return mix(a, b, t);
      if (t < 2.0) return mix(b, c, t - 1.0);
      if (t < 3.0) return mix(c, d, t - 2.0);
      return mix(d, e, t - 3.0);
    }
    vec3 hue(float h) {
      vec3 k = clamp(abs(mod(h * 6.0 + vec3(0.0, 4.0, 2.0), 6.0) - 3.0) - 1.0, 0.0, 1.0);
      return mix(vec3(1.0), k, 0.65) * 0.92;
    }
    void main() {
      vec3 c = u_rotation * a_centre;
      c.z -= u_distance;
      vec3 p = c + vec3(a_corner * a_radius, 0.0);
      v_uv = a_corner;
      v_z = c.z;
      v_r = a_radius;
      if (u_mode == 0) {
        v_color = ramp(float(a_event) / max(u_max_event, 1.0));
      } else if (u_mode == 1) {
        v_color = ramp(0.5 + (c.z + u_distance) / (2.0 * u_radius));
      } else {
        uint h = a_event * 2654435761u;
        v_color = hue(float(h >> 8u) / 16777216.0);
      }
      float depth = (-2.0 * p.z - (u_far + u_near)) / (u_far - u_near);
      gl_Position = vec4(p.x / u_half.x, p.y / u_half.y, depth, 1.0);
    }`;
  const fragmentSource = `#version 300 es
    precision highp float;
    uniform float u_near;
    uniform float u_far;
    in vec2 v_uv;
    in vec3 v_color;
    in float v_z;
    in float v_r;
    out vec4 color;
    void main() {
      float r2 = dot(v_uv, v_uv);
      if (r2 > 1.0) discard;
      vec3 n = vec3(v_uv, sqrt(1.0 - r2));
      float light = max(dot(n, normalize(vec3(-0.4, 0.5, 0.8))), 0.0);
      color = vec4(v_color * (0.28 + 0.72 * light) + 0.12 * pow(light, 24.0), 1.0);
      float z = v_z + n.z * v_r;
      float ndc = (-2.0 * z - (u_far + u_near)) / (u_far - u_near);
      gl_FragDepth = 0.5 * ndc + 0.5;
    }`;

  function compile(type, source) {
    const shader = gl.createShader(type);
    gl.shaderSource(shader, source);
    gl.compileShader(shader);
    if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
      throw new Error("shader: " + gl.getShaderInfoLog(shader));
    }
    return shader;
  }
  const program = gl.createProgram();
  gl.attachShader(program, compile(gl.VERTEX_SHADER, vertexSource));
  gl.attachShader(program, compile(gl.FRAGMENT_SHADER, fragmentSource));
  gl.linkProgram(program);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
    throw new Error("program: " + gl.getProgramInfoLog(program));
  }
  gl.useProgram(program);
  const uniform = {};
  for (const name of ["u_rotation", "u_distance", "u_half", "u_near", "u_far", "u_radius",
                      "u_max_event", "u_mode"]) {
    uniform[name] = gl.getUniformLocation(program, name);
  }

  const vao = gl.createVertexArray();
  gl.bindVertexArray(vao);
  function attribute(name, array, size, integer, divisor) {
    const location = gl.getAttribLocation(program, name);
    gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
    gl.bufferData(gl.ARRAY_BUFFER, array, gl.STATIC_DRAW);
    gl.enableVertexAttribArray(location);
    if (integer) {
      gl.vertexAttribIPointer(location, size, gl.UNSIGNED_INT, 0, 0);
    } else {
      gl.vertexAttribPointer(location, size, gl.FLOAT, false, 0, 0);
    }
    gl.vertexAttribDivisor(location, divisor);
  }
  attribute("a_corner", new Float32Array([-1, -1, 1, -1, -1, 1, 1, 1]), 2, false, 0);
  attribute("a_centre", centres, 3, false, 1);
  attribute("a_event", events, 1, true, 1);
  if (radii) {
    attribute("a_radius", radii, 1, false, 1);
  } else {
    const location = gl.getAttribLocation(program, "a_radius");
    gl.disableVertexAttribArray(location);
    gl.vertexAttrib1f(location, 1.0);
  }
  gl.enable(gl.DEPTH_TEST);

  // View state: a rotation (rows are the screen axes in aggregate coordinates), and the half
  // height of the orthographic view in r0.
  const radius = data.radius;
  const distance = radius + 10.0;
  let rotation, halfHeight;
  function reset() {
    rotation = [1, 0, 0, 0, 1, 0, 0, 0, 1];
    turn(0.5, 0.35);
    halfHeight = radius * 1.08;
  }
  function multiply(a, b) {
    const m = new Array(9);
    for (let i = 0; i < 3; i++) {
      for (let j = 0; j < 3; j++) {
        m[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
      }
    }
    return m;
  }
  function turn(yaw, pitch) {
    const cy = Math.cos(yaw), sy = Math.sin(yaw), cp = Math.cos(pitch), sp = Math.sin(pitch);
    const aboutY = [cy, 0, sy, 0, 1, 0, -sy, 0, cy];
    const aboutX = [1, 0, 0, 0, cp, -sp, 0, sp, cp];
    rotation = multiply(aboutX, multiply(aboutY, rotation));
  }
  reset();

  const modes = { event: 0, depth: 1, projectile: 2 };
  const select = document.getElementById("color");
  select.value = data.color in modes ? data.color : "event";

  function niceLength(target) {
    const power = Math.pow(10, Math.floor(Math.log10(target)));
    for (const step of [5, 2, 1]) {
      if (step * power <= target) return step * power;
    }
    return power;
  }
  function scaleBar(pixelsPerR0) {
    const um = data.r0_um;
    const unit = um ? "\u00b5m" : "r0";
    const perUnit = um ? pixelsPerR0 / um : pixelsPerR0;
    const length = niceLength((0.22 * canvas.clientWidth) / perUnit);
    document.getElementById("scale-bar").style.width = Math.round(length * perUnit) + "px";
    document.getElementById("scale-label").textContent = length + " " + unit;
  }

  function draw(count) {
    const ratio = window.devicePixelRatio || 1;
    const width = Math.max(1, Math.round(canvas.clientWidth * ratio));
    const height = Math.max(1, Math.round(canvas.clientHeight * ratio));
    if (canvas.width !== width || canvas.height !== height) {
      canvas.width = width;
      canvas.height = height;
    }
    gl.viewport(0, 0, width, height);
    gl.clearColor(0.122, 0.122, 0.141, 1.0);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    // Row-major rotation into a column-major mat3: transpose.
    const r = rotation;
    gl.uniformMatrix3fv(uniform.u_rotation, false,
                        [r[0], r[3], r[6], r[1], r[4], r[7], r[2], r[5], r[8]]);
    gl.uniform1f(uniform.u_distance, distance);
    gl.uniform2f(uniform.u_half, halfHeight * width / height, halfHeight);
    gl.uniform1f(uniform.u_near, 1.0);
    gl.uniform1f(uniform.u_far, distance + radius + 2.0);
    gl.uniform1f(uniform.u_radius, radius);
    gl.uniform1f(uniform.u_max_event, data.max_event);
    gl.uniform1i(uniform.u_mode, modes[select.value] || 0);
    gl.drawArraysInstanced(gl.TRIANGLE_STRIP, 0, 4, count);
    scaleBar(canvas.clientHeight / (2 * halfHeight));
  }

  // Level of detail while dragging: a shorter prefix of the shuffled monomers when frames are
  // slow, the whole set again when the mouse is released.
  let lodCount = shown, pending = false, dragging = false, last = 0, lastFrame = 0;
  const lod = document.getElementById("lod");
  const lodNote = lod.textContent;
  function frame(now) {
    pending = false;
    if (dragging && lastFrame > 0) {
      const took = now - lastFrame;
      if (took > 40 && lodCount > 20000) lodCount = Math.max(20000, Math.floor(lodCount * 0.6));
      else if (took < 20 && lodCount < shown) lodCount = Math.min(shown, Math.ceil(lodCount * 1.5));
    }
    lastFrame = now;
    const count = dragging ? lodCount : shown;
    draw(count);
    lod.textContent = count < shown ? " (drawing " + count + " while moving)" : lodNote;
  }
  function request() {
    if (!pending) {
      pending = true;
      requestAnimationFrame(frame);
    }
  }
  canvas.addEventListener("mousedown", (e) => {
    dragging = true;
    last = [e.clientX, e.clientY];
    lastFrame = 0;
    canvas.style.cursor = "grabbing";
  });
  window.addEventListener("mousemove", (e) => {
    if (!dragging) return;
    turn((e.clientX - last[0]) * 0.008, (e.clientY - last[1]) * 0.008);
    last = [e.clientX, e.clientY];
    request();
  });
  window.addEventListener("mouseup", () => {
    if (!dragging) return;
    dragging = false;
    canvas.style.cursor = "grab";
    request();
  });
  canvas.addEventListener("wheel", (e) => {
    e.preventDefault();
    halfHeight = Math.min(radius * 20, Math.max(2, halfHeight * Math.exp(e.deltaY * 0.001)));
    request();
  }, { passive: false });
  canvas.addEventListener("dblclick", () => {
    reset();
    request();
  });
  select.addEventListener("change", request);
  window.addEventListener("resize", request);

  draw(shown);
  const status = gl.getError();
  if (status !== gl.NO_ERROR) fail("WebGL error " + status + " while drawing");
  document.body.dataset.ready = "true";
  document.title = data.title + " (" + data.total + " monomers)";
})();
