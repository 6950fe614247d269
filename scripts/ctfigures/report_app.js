// report_app.js: the page of report.html (scripts/ctfigures/html.py inlines it): the replays of
// the reference runs with three.js, the plots with plotly.js, and window.ctReport for tests.
(function () {
  "use strict";
  var state = window.ctReport = {ready: false, runs: [], frames_loaded: 0, errors: []};
  window.addEventListener("error", function (e) { state.errors.push(String(e.message)); });
  var data = JSON.parse(document.getElementById("ct-data").textContent);

  function publish() { document.getElementById("ct-state").textContent = JSON.stringify(state); }

  // ------------------------------------------------------------------ the replays
  var view = document.getElementById("view");
  var renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  renderer.setSize(view.clientWidth, view.clientHeight);
  renderer.setClearColor(0xf4f4f4);
  view.appendChild(renderer.domElement);
  var scene = new THREE.Scene();
  var camera = new THREE.PerspectiveCamera(40, view.clientWidth / view.clientHeight, 0.05, 100);
  var controls = new THREE.OrbitControls(camera, renderer.domElement);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x666666, 1.0));
  var sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(3, 5, 2);
  scene.add(sun);
  var floor = new THREE.Mesh(new THREE.PlaneGeometry(40, 40),
                             new THREE.MeshLambertMaterial({color: 0xdddddd}));
  floor.rotation.x = -Math.PI / 2;
  scene.add(floor);
  var grid = new THREE.GridHelper(40, 80, 0x999999, 0xbbbbbb);
  grid.position.y = 0.001;
  scene.add(grid);

  // the scene is in metres, Y up. A walker-skeleton file is too (docs/export.md); a clip's
  // hierarchy is in the clip's units and axes: its skeleton is scaled by the clip's metres per
  // unit and turned so that the clip's up axis is the scene's (rig: html.py's _rig)
  var AXES = {"+X": [1, 0, 0], "-X": [-1, 0, 0], "+Y": [0, 1, 0], "-Y": [0, -1, 0],
              "+Z": [0, 0, 1], "-Z": [0, 0, -1]};
  function rigFrame(rig) {
    var q = new THREE.Quaternion();
    if (rig) q.setFromUnitVectors(new THREE.Vector3().fromArray(AXES[rig.up]), new THREE.Vector3(0, 1, 0));
    return {scale: rig ? rig.metres_per_unit : 1, quaternion: q};
  }

  // a body: its skeleton from the BVH text (in the rig's frame), spheres at the joints, sticks
  // along the bones
  function Body(text, color, opacity, rig) {
    var res = new THREE.BVHLoader().parse(text);
    this.bones = res.skeleton.bones;
    this.root = this.bones[0];
    var f = rigFrame(rig);
    this.frame = new THREE.Group();
    this.frame.scale.setScalar(f.scale);
    this.frame.quaternion.copy(f.quaternion);
    this.frame.add(this.root);
    scene.add(this.frame);
    // the clip's tracks name ".bones[<name>]": the mixer's root carries the skeleton
    this.holder = new THREE.Object3D();
    this.holder.skeleton = res.skeleton;
    this.mixer = new THREE.AnimationMixer(this.holder);
    // played once and held: looping, the mixer wraps the last frame (at the clip's duration)
    // round to the first; reset at each frame set, as a finished action no longer moves
    this.action = this.mixer.clipAction(res.clip);
    this.action.setLoop(THREE.LoopOnce, 1);
    this.action.clampWhenFinished = true;
    this.action.play();
    this.frames = res.clip.tracks.length ? res.clip.tracks[0].times.length : 0;
    this.frameTime = this.frames > 1 ? res.clip.duration / (this.frames - 1) : 0.01;
    var mat = new THREE.MeshLambertMaterial({color: color, transparent: opacity < 1,
                                             opacity: opacity});
    this.meshes = [];
    for (var i = 0; i < this.bones.length; i++) {
      var b = this.bones[i];
      var ball = new THREE.Mesh(new THREE.SphereGeometry(0.025, 10, 8), mat);
      scene.add(ball);
      var stick = null;
      if (b.parent && b.parent.isBone) {
        stick = new THREE.Mesh(new THREE.CylinderGeometry(0.018, 0.018, 1, 8), mat);
        scene.add(stick);
      }
      this.meshes.push({bone: b, ball: ball, stick: stick});
    }
  }
  Body.prototype.setFrame = function (k) {
    this.action.reset();
    this.mixer.setTime(k * this.frameTime);
    this.frame.updateMatrixWorld(true);
    var a = new THREE.Vector3(), p = new THREE.Vector3(), up = new THREE.Vector3(0, 1, 0);
    for (var i = 0; i < this.meshes.length; i++) {
      var m = this.meshes[i];
      m.bone.getWorldPosition(a);
      m.ball.position.copy(a);
      if (m.stick) {
        m.bone.parent.getWorldPosition(p);
        var d = a.clone().sub(p), len = d.length();
        m.stick.position.copy(p).add(a).multiplyScalar(0.5);
        m.stick.scale.set(1, Math.max(len, 1e-6), 1);
        m.stick.quaternion.setFromUnitVectors(up, d.normalize());
      }
    }
  };
  Body.prototype.signature = function () {
    var v = new THREE.Vector3(), s = 0;
    for (var i = 0; i < this.bones.length; i++) {
      this.bones[i].getWorldPosition(v);
      s += v.x * 1.3 + v.y * 1.7 + v.z * 1.9;
    }
    return s;
  };
  Body.prototype.dispose = function () {
    scene.remove(this.frame);
    for (var i = 0; i < this.meshes.length; i++) {
      scene.remove(this.meshes[i].ball);
      if (this.meshes[i].stick) scene.remove(this.meshes[i].stick);
    }
  };
  Body.prototype.boneNamed = function (name) {
    for (var i = 0; i < this.bones.length; i++) if (this.bones[i].name === name) return this.bones[i];
    return null;
  };

  var pointMat = {on: new THREE.MeshLambertMaterial({color: 0xdd2222}),
                  off: new THREE.MeshLambertMaterial({color: 0xffffff})};
  var cur = null, frame = 0, playing = false, last = null;
  var slider = document.getElementById("frame"), timeLabel = document.getElementById("time");

  function load(i) {
    var rp = data.replays[i];
    if (cur) {
      cur.trainee.dispose();
      cur.coach.dispose();
      cur.points.forEach(function (p) { scene.remove(p.mesh); });
      if (cur.strip) scene.remove(cur.strip);
    }
    var trainee = new Body(rp.trainee_bvh, 0x2255cc, 1.0, rp.rig);
    var coach = new Body(rp.coach_bvh, 0x888888, 0.35, rp.rig);
    var points = [];
    ["r", "l"].forEach(function (s) {
      var P = rp.points[s];
      function point(o) {
        o.mesh = new THREE.Mesh(new THREE.SphereGeometry(0.018, 8, 6), pointMat.off);
        o.ground = P.ground;
        scene.add(o.mesh);
        points.push(o);
      }
      if (!rp.rig) {
        // the walker's four points (trajectory.csv), across at its foot
        var foot = trainee.boneNamed(s + "_foot") || trainee.boneNamed(s + "_shank");
        for (var k = 0; k < P.x.length; k++) point({x: P.x[k], z: P.z[k], foot: foot});
        return;
      }
      // a clip: the points are the clip's own foot joints (the role map's ankle and toe, and
      // the End Site beyond the last when it has a length), coloured by the walker's points
      // there: the ankle by the heel and foot base, the toe by the toe base and tip
      var zs = function (ks) {
        return P.z[0].map(function (_, f) { return Math.min.apply(null, ks.map(function (k) { return P.z[k][f]; })); });
      };
      var heel = zs([0, 1]), toe = zs([2, 3]);
      rp.rig.feet[s].forEach(function (name, i) {
        var bone = trainee.boneNamed(name);
        if (!bone) { state.errors.push("no joint " + name + " in " + rp.id + "'s trainee.bvh"); return; }
        point({bone: bone, contact: i === 0 ? heel : toe});
        if (i === rp.rig.feet[s].length - 1) {
          bone.children.forEach(function (c) {
            if (c.name === "ENDSITE" && c.position.length() > 0) point({bone: c, contact: toe});
          });
        }
      });
    });
    // a terrain: the ground under the feet along the path, a strip 1.2 m wide
    var strip = null;
    if (rp.ground && rp.ground.length > 1) {
      var pos = [], idx = [];
      rp.ground.forEach(function (g, i) {
        pos.push(-0.6, g[1], g[0], 0.6, g[1], g[0]);
        if (i > 0) idx.push(2 * i - 2, 2 * i - 1, 2 * i, 2 * i - 1, 2 * i + 1, 2 * i);
      });
      var geo = new THREE.BufferGeometry();
      geo.setAttribute("position", new THREE.Float32BufferAttribute(pos, 3));
      geo.setIndex(idx);
      geo.computeVertexNormals();
      strip = new THREE.Mesh(geo, new THREE.MeshLambertMaterial({color: 0xb08a5a, side: THREE.DoubleSide}));
      scene.add(strip);
    }
    cur = {rp: rp, trainee: trainee, coach: coach, points: points, strip: strip};
    slider.max = String(rp.frames - 1);
    var ev = document.getElementById("events"), ticks = document.getElementById("ticks");
    ev.innerHTML = "";
    ticks.innerHTML = "";
    rp.events.forEach(function (e) {   // the events marked on the slider too
      var o = document.createElement("option");
      o.value = String(e.frame);
      ticks.appendChild(o);
    });
    rp.events.forEach(function (e) {
      var b = document.createElement("button");
      b.textContent = e.side + " " + e.kind + " " + (e.frame / rp.fps).toFixed(2) + " s";
      b.onclick = function () { setFrame(e.frame); };
      ev.appendChild(b);
    });
    var found = false;
    state.runs.forEach(function (r) { if (r.id === rp.id) found = true; });
    if (!found) {
      state.runs.push({id: rp.id, mode: rp.mode, frames: rp.frames, trainee_frames: trainee.frames,
                       coach_frames: coach.frames, ground_samples: rp.ground.length,
                       clip: rp.rig ? rp.rig.clip : null, foot_points: points.length,
                       metres_per_unit: rp.rig ? rp.rig.metres_per_unit : 1});
      state.frames_loaded += trainee.frames + coach.frames;
    }
    // seen from the walker's right (file axes: X left, Y up, Z forward), a little ahead; a
    // clip from the right of where it faces, in the scene's axes
    var fwd = new THREE.Vector3(0, 0, 1), upY = new THREE.Vector3(0, 1, 0);
    if (rp.rig) {
      fwd.fromArray(rp.rig.facing).applyQuaternion(rigFrame(rp.rig).quaternion);
      fwd.y = 0;
      if (fwd.length() < 1e-6) fwd.set(0, 0, 1);
      fwd.normalize();
    }
    var right = fwd.clone().cross(upY);
    controls.target.set(0, 0.8, 0);
    camera.position.set(0, 1.3, 0).addScaledVector(right, 3.2).addScaledVector(fwd, 1.2);
    setFrame(0);
  }

  function setFrame(k, quiet) {
    if (!cur) return;
    frame = Math.max(0, Math.min(cur.rp.frames - 1, Math.round(k)));
    cur.trainee.setFrame(frame);
    cur.coach.setFrame(frame);
    var fp = new THREE.Vector3();
    cur.points.forEach(function (p) {
      if (p.bone) {   // a clip's foot joint, where the rig puts it
        p.bone.getWorldPosition(p.mesh.position);
        p.mesh.material = p.contact[frame] <= cur.rp.contact_height ? pointMat.on : pointMat.off;
        return;
      }
      if (p.foot) p.foot.getWorldPosition(fp);
      // file axes: X = the walker's y (from the foot), Y = its z, Z = its x
      p.mesh.position.set(fp.x, p.z[frame] + (p.ground.length ? p.ground[frame] : 0), p.x[frame]);
      p.mesh.material = p.z[frame] <= cur.rp.contact_height ? pointMat.on : pointMat.off;
    });
    // the camera follows the trainee's pelvis, keeping the user's orbit around it
    var pelvis = new THREE.Vector3(), offset = camera.position.clone().sub(controls.target);
    cur.trainee.root.getWorldPosition(pelvis);
    controls.target.set(pelvis.x, 0.8, pelvis.z);
    camera.position.copy(controls.target).add(offset);
    controls.update();
    slider.value = String(frame);
    timeLabel.textContent = (frame / cur.rp.fps).toFixed(3) + " s";
    if (!quiet) renderer.render(scene, camera);
  }

  // the loaded replay measured over every frame, in the scene's metres (the floor at y = 0):
  // each body's height (the median over the frames of its joints' vertical extent) and lowest
  // joint, the lowest foot point drawn and how far a foot point gets from the trainee's nearest
  // joint (the points belong on its feet); for tests (window.ctReport)
  function measure() {
    var v = new THREE.Vector3(), w = new THREE.Vector3(), out = {}, keep = frame;
    var bodies = {trainee: cur.trainee, coach: cur.coach}, ext = {trainee: [], coach: []};
    var low = {trainee: Infinity, coach: Infinity}, pmin = Infinity, poff = 0;
    for (var k = 0; k < cur.rp.frames; k++) {
      setFrame(k, true);
      for (var name in bodies) {
        var lo = Infinity, hi = -Infinity, bones = bodies[name].bones;
        for (var i = 0; i < bones.length; i++) {
          bones[i].getWorldPosition(v);
          lo = Math.min(lo, v.y);
          hi = Math.max(hi, v.y);
        }
        ext[name].push(hi - lo);
        low[name] = Math.min(low[name], lo);
      }
      cur.points.forEach(function (p) {
        pmin = Math.min(pmin, p.mesh.position.y);
        var near = Infinity;
        cur.trainee.bones.forEach(function (b) {
          b.getWorldPosition(w);
          near = Math.min(near, w.distanceTo(p.mesh.position));
        });
        poff = Math.max(poff, near);
      });
    }
    for (var n in bodies) {
      var e = ext[n].slice().sort(function (a, b) { return a - b; });
      out[n] = {height_m: e[Math.floor(e.length / 2)], lowest_joint_m: low[n]};
    }
    out.lowest_foot_point_m = pmin;
    out.foot_point_off_body_m = poff;
    setFrame(keep, true);
    return out;
  }

  slider.addEventListener("input", function () { playing = false; setFrame(+slider.value); });
  document.getElementById("play").onclick = function () {
    playing = !playing;
    this.textContent = playing ? "pause" : "play";
    last = null;
  };
  controls.addEventListener("change", function () { renderer.render(scene, camera); });
  function tick(now) {
    if (playing && cur) {
      if (last !== null) {
        var speed = +document.getElementById("speed").value;
        var next = frame + (now - last) / 1000 * cur.rp.fps * speed;
        setFrame(next >= cur.rp.frames - 1 ? 0 : next);
      }
      last = now;
    }
    requestAnimationFrame(tick);
  }

  var runSel = document.getElementById("run");
  data.replays.forEach(function (rp, i) {
    var o = document.createElement("option");
    o.value = String(i);
    o.textContent = (rp.rig ? rp.rig.clip + ": " : "") + rp.title + " (" + rp.id + ")";
    runSel.appendChild(o);
  });
  runSel.onchange = function () { load(+runSel.value); };

  // ------------------------------------------------------------------ the plots
  var sw = data.sweep;
  function fill(sel, items, none) {
    if (none) { var o = document.createElement("option"); o.value = ""; o.textContent = "(none)"; sel.appendChild(o); }
    items.forEach(function (it) {
      var o = document.createElement("option");
      o.value = it.value; o.textContent = it.label; sel.appendChild(o);
    });
  }
  var pm = document.getElementById("pmetric"), px = document.getElementById("px");
  var py = document.getElementById("py"), pby = document.getElementById("pby");
  fill(pm, sw.metrics.map(function (m) { return {value: m.key, label: m.key + (m.unit ? " (" + m.unit + ")" : "")}; }));
  var keyItems = sw.keys.map(function (k) { return {value: k, label: k}; });
  fill(px, keyItems); fill(py, keyItems, true); fill(pby, keyItems, true);
  pm.value = sw.metrics.some(function (m) { return m.key === "liftoff_kink_ratio"; }) ? "liftoff_kink_ratio" : sw.metrics[0].key;
  var numericKey = sw.keys.filter(function (k) { return typeof sw.values[k][0] === "number"; });
  px.value = numericKey.length ? numericKey[0] : (sw.keys[0] || "");
  if (sw.keys.indexOf("correction.mode") >= 0 && px.value !== "correction.mode") pby.value = "correction.mode";

  function same(a, b) { return JSON.stringify(a) === JSON.stringify(b); }
  function runAt(fixed) {
    for (var i = 0; i < sw.runs.length; i++) {
      var r = sw.runs[i], ok = true;
      for (var k in fixed) if (!same(r.params[k], fixed[k])) { ok = false; break; }
      if (ok) return r;
    }
    return null;
  }
  function drawPlot() {
    var m = pm.value, x = px.value, y = py.value, by = pby.value;
    var base = {};
    for (var k in sw.ref) if (k !== x && k !== y && k !== by) base[k] = sw.ref[k];
    if (!x) return;
    var traces = [], xs = sw.values[x];
    if (!y) {
      (by ? sw.values[by] : [null]).forEach(function (bv) {
        var t = {x: [], y: [], text: [], mode: "lines+markers", type: "scatter",
                 name: by ? by + " = " + JSON.stringify(bv) : m};
        xs.forEach(function (xv) {
          var f = Object.assign({}, base); f[x] = xv; if (by) f[by] = bv;
          var r = runAt(f);
          t.x.push(xv); t.y.push(r && r.metrics[m] !== undefined ? r.metrics[m] : null);
          t.text.push(r ? r.dir : "");
        });
        traces.push(t);
      });
      Plotly.newPlot("plot", traces, {xaxis: {title: x}, yaxis: {title: m}, margin: {t: 20}});
    } else {
      var ys = sw.values[y], z = [], text = [];
      ys.forEach(function (yv) {
        var row = [], trow = [];
        xs.forEach(function (xv) {
          var f = Object.assign({}, base); f[x] = xv; f[y] = yv;
          var r = runAt(f);
          row.push(r && r.metrics[m] !== undefined ? r.metrics[m] : null);
          trow.push(r ? r.dir : "");
        });
        z.push(row); text.push(trow);
      });
      Plotly.newPlot("plot", [{type: "heatmap", x: xs.map(String), y: ys.map(String), z: z,
                              text: text, colorscale: "Viridis",
                              hovertemplate: x + " %{x}<br>" + y + " %{y}<br>" + m + " %{z}<extra>%{text}</extra>"}],
                     {xaxis: {title: x, type: "category"}, yaxis: {title: y, type: "category"}, margin: {t: 20}});
    }
    document.getElementById("plot").on("plotly_click", function (ev) {
      var p = ev.points && ev.points[0];
      if (p && p.text) window.open(p.text + "/run.json");
    });
  }
  [pm, px, py, pby].forEach(function (s) { s.onchange = drawPlot; });

  // ------------------------------------------------------------------ start
  try {
    if (data.replays.length) load(0);
    drawPlot();
    if (location.hash.indexOf("selftest") >= 0) {
      // the slider moves the pose: the bones' positions at frame 0 and at the middle
      var before = cur ? cur.trainee.signature() : 0;
      if (cur) { slider.value = String(Math.floor(cur.rp.frames / 2)); slider.dispatchEvent(new Event("input")); }
      var after = cur ? cur.trainee.signature() : 0;
      state.pose_signatures = [before, after];
      state.slider_changes_pose = cur ? Math.abs(after - before) > 1e-6 : false;
      // and back: the last frame, then the middle again gives the middle's pose
      if (cur) { setFrame(cur.rp.frames - 1); setFrame(Math.floor(cur.rp.frames / 2)); }
      state.slider_back_same_pose = cur ? Math.abs(cur.trainee.signature() - after) < 1e-6 : false;
      // every replay loaded once, and measured
      for (var i = 0; i < data.replays.length; i++) {
        load(i);
        var m = measure();
        state.runs.forEach(function (r) { if (r.id === cur.rp.id) Object.assign(r, m); });
      }
      if (data.replays.length) load(0);
      if (cur) setFrame(Math.floor(cur.rp.frames / 2));
    }
  } catch (e) {
    state.errors.push(String(e && e.stack || e));
  }
  state.ready = true;
  publish();
  requestAnimationFrame(tick);
})();
