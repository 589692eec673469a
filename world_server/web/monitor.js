// The monitor's page: draws the snapshots the monitor pushes over /ws on a canvas (the field
// from above, world frame: mm, x to the right, y up), sends the controls' commands, places a
// dragged robot or ball, shows the selected robot's camera image and the CPU report of each
// robot run with --cpu, and in replay mode plays a recording from /recording.jsonl. window.__monitor exposes what tests need.
(function () {
  'use strict';

  const canvas = document.getElementById('field');
  const ctx = canvas.getContext('2d');
  const el = (id) => document.getElementById(id);

  // The 2004 field until /info says otherwise.
  let field = {
    field_length: 4200, field_width: 2700, wall_margin: 200, goal_width: 600,
    goal_depth: 300, goal_post_radius: 20, ball_radius: 42,
  };
  let mode = 'live';
  let snapshot = null;
  let socket = null;
  let framesReceived = 0;
  let selectedId = null;
  let drag = null;  // {kind, id, wx, wy, px, py, moved}
  const view = { scale: 1, halfX: 1, halfY: 1 };

  const TEAM_COLOUR = { red: '#e53935', blue: '#1e88e5' };
  // The league's goals were painted yellow and sky blue; which end is which is our choice.
  const GOAL_COLOUR_MINUS_X = '#4fc3f7';
  const GOAL_COLOUR_PLUS_X = '#fdd835';
  const DRAG_THRESHOLD_PX = 4;

  // ---- Geometry: world mm <-> canvas pixels <-> page (client) pixels ----

  function layout() {
    view.halfX = field.field_length / 2 + Math.max(field.wall_margin, field.goal_depth) + 80;
    view.halfY = field.field_width / 2 + field.wall_margin + 80;
    canvas.width = 1000;
    canvas.height = Math.round(1000 * view.halfY / view.halfX);
    view.scale = canvas.width / (2 * view.halfX);
  }

  function toCanvas(x, y) {
    return { x: canvas.width / 2 + x * view.scale, y: canvas.height / 2 - y * view.scale };
  }

  function canvasFromClient(cx, cy) {
    const rect = canvas.getBoundingClientRect();
    return {
      x: (cx - rect.left) * canvas.width / rect.width,
      y: (cy - rect.top) * canvas.height / rect.height,
    };
  }

  function clientFromWorld(x, y) {
    const p = toCanvas(x, y);
    const rect = canvas.getBoundingClientRect();
    return {
      x: rect.left + p.x * rect.width / canvas.width,
      y: rect.top + p.y * rect.height / canvas.height,
    };
  }

  function worldFromClient(cx, cy) {
    const p = canvasFromClient(cx, cy);
    return {
      x: (p.x - canvas.width / 2) / view.scale,
      y: (canvas.height / 2 - p.y) / view.scale,
    };
  }

  // ---- Drawing ----

  function line(x0, y0, x1, y1) {
    const a = toCanvas(x0, y0);
    const b = toCanvas(x1, y1);
    ctx.beginPath();
    ctx.moveTo(a.x, a.y);
    ctx.lineTo(b.x, b.y);
    ctx.stroke();
  }

  function drawField() {
    const hl = field.field_length / 2;
    const hw = field.field_width / 2;
    const m = field.wall_margin;
    const gw = field.goal_width / 2;
    const gd = field.goal_depth;
    ctx.fillStyle = '#20242a';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    // Carpet inside the walls.
    const c0 = toCanvas(-hl - m, hw + m);
    ctx.fillStyle = '#2e7d32';
    ctx.fillRect(c0.x, c0.y, 2 * (hl + m) * view.scale, 2 * (hw + m) * view.scale);
    // Goals: boxes behind the goal lines.
    for (const side of [-1, 1]) {
      const g0 = toCanvas(side < 0 ? -hl - gd : hl, gw);
      ctx.fillStyle = side < 0 ? GOAL_COLOUR_MINUS_X : GOAL_COLOUR_PLUS_X;
      ctx.fillRect(g0.x, g0.y, gd * view.scale, 2 * gw * view.scale);
    }
    // Lines, 25 mm wide as the league's.
    ctx.strokeStyle = '#ffffff';
    ctx.lineWidth = Math.max(1, 25 * view.scale);
    const f0 = toCanvas(-hl, hw);
    ctx.strokeRect(f0.x, f0.y, 2 * hl * view.scale, 2 * hw * view.scale);
    line(0, -hw, 0, hw);
    const centre = toCanvas(0, 0);
    ctx.fillStyle = '#ffffff';
    ctx.beginPath();
    ctx.arc(centre.x, centre.y, Math.max(2, 30 * view.scale), 0, 2 * Math.PI);
    ctx.fill();
    // Walls, with a gap at each goal mouth; the goal box's sides and back.
    ctx.strokeStyle = '#cfd8dc';
    ctx.lineWidth = Math.max(2, 40 * view.scale);
    line(-hl - m, hw + m, hl + m, hw + m);
    line(-hl - m, -hw - m, hl + m, -hw - m);
    for (const side of [-1, 1]) {
      const wx = side * (hl + m);
      line(wx, hw + m, wx, gw);
      line(wx, -hw - m, wx, -gw);
      const back = side * (hl + gd);
      line(side * hl, gw, back, gw);
      line(side * hl, -gw, back, -gw);
      line(back, -gw, back, gw);
    }
    // Posts.
    ctx.fillStyle = '#ffffff';
    for (const sx of [-1, 1]) {
      for (const sy of [-1, 1]) {
        const p = toCanvas(sx * hl, sy * gw);
        ctx.beginPath();
        ctx.arc(p.x, p.y, Math.max(2, field.goal_post_radius * view.scale * 1.5), 0, 2 * Math.PI);
        ctx.fill();
      }
    }
  }

  function drawRobot(robot, ghost) {
    const p = toCanvas(robot.x, robot.y);
    const s = view.scale;
    ctx.save();
    ctx.translate(p.x, p.y);
    ctx.rotate(-robot.heading);  // the canvas's y points down
    ctx.globalAlpha = ghost ? 0.45 : (robot.off_field ? 0.3 : 1.0);
    ctx.fillStyle = TEAM_COLOUR[robot.team] || '#999';
    ctx.fillRect(-robot.length * s / 2, -robot.width * s / 2, robot.length * s, robot.width * s);
    ctx.lineWidth = robot.id === selectedId ? 3 : 1;
    ctx.strokeStyle = robot.id === selectedId ? '#ffffff' : '#111';
    ctx.strokeRect(-robot.length * s / 2, -robot.width * s / 2, robot.length * s, robot.width * s);
    // Heading arrow.
    const tip = robot.length * s / 2 + 10;
    ctx.strokeStyle = '#ffffff';
    ctx.fillStyle = '#ffffff';
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(0, 0);
    ctx.lineTo(tip - 6, 0);
    ctx.stroke();
    ctx.beginPath();
    ctx.moveTo(tip, 0);
    ctx.lineTo(tip - 8, -5);
    ctx.lineTo(tip - 8, 5);
    ctx.closePath();
    ctx.fill();
    // Where the head looks: from the head at the front, 600 mm out.
    ctx.translate(robot.length * s / 2, 0);
    ctx.rotate(-(robot.head_pan || 0));
    ctx.strokeStyle = '#fff59d';
    ctx.lineWidth = 1.5;
    ctx.setLineDash([5, 4]);
    ctx.beginPath();
    ctx.moveTo(0, 0);
    ctx.lineTo(600 * s, 0);
    ctx.stroke();
    ctx.restore();
    if (robot.frozen) {
      ctx.fillStyle = '#ffffff';
      ctx.font = '11px sans-serif';
      ctx.fillText('frozen', p.x - 15, p.y + 4);
    }
    ctx.fillStyle = '#ffffff';
    ctx.font = '12px sans-serif';
    ctx.textAlign = 'center';
    ctx.fillText(robot.name || String(robot.id), p.x,
      p.y - Math.max(robot.length, robot.width) * s / 2 - 14);
    ctx.textAlign = 'start';
  }

  function drawBall(ball, ghost) {
    const p = toCanvas(ball.x, ball.y);
    ctx.globalAlpha = ghost ? 0.45 : 1.0;
    ctx.fillStyle = '#ff8f00';
    ctx.strokeStyle = '#3e2723';
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.arc(p.x, p.y, Math.max(4, field.ball_radius * view.scale), 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
    ctx.globalAlpha = 1.0;
  }

  function draw() {
    drawField();
    if (!snapshot) return;
    for (const robot of snapshot.robots) drawRobot(robot, false);
    drawBall(snapshot.ball, false);
    if (drag && drag.moved) {
      if (drag.kind === 'ball') {
        drawBall({ x: drag.wx, y: drag.wy }, true);
      } else {
        const robot = snapshot.robots.find((r) => r.id === drag.id);
        if (robot) drawRobot(Object.assign({}, robot, { x: drag.wx, y: drag.wy }), true);
      }
    }
  }

  // ---- The status line, the controls and the panel ----

  function showMessage(text) {
    el('message').textContent = text || '';
  }

  function updateStatus() {
    if (!snapshot) return;
    const badge = el('mode');
    if (mode === 'replay') {
      badge.textContent = 'replay';
      badge.className = 'badge replay';
    } else {
      badge.textContent = snapshot.paused ? 'paused' : 'running';
      badge.className = snapshot.paused ? 'badge paused' : 'badge';
      el('pause').textContent = snapshot.paused ? 'Resume' : 'Pause';
      el('step').disabled = !snapshot.paused;
      if (document.activeElement !== el('speed')) {
        el('speed').value = String(Math.log2(snapshot.speed || 1));
      }
      el('speed-value').textContent = (snapshot.speed || 1).toFixed(2) + 'x';
    }
    el('score').innerHTML = '<span class="red">' + snapshot.score[0] + '</span> : ' +
      '<span class="blue">' + snapshot.score[1] + '</span>';
    el('tick').textContent = 'tick ' + snapshot.tick;
    updatePanel();
    updateCpu();
  }

  // The CPU report of each robot run with --cpu (docs/cpu.md): a table per robot, a row per
  // object, as aibo-robot prints it at the end of a run. Rebuilt from each snapshot; the
  // robots' strings go in as text, never as markup.
  const CPU_COLUMNS = [
    ['object', 'object', (o) => o.object],
    ['handlers', 'handlers measured', (o) => String(o.handlers)],
    ['cpu', 'share of one CPU', (o) => o.cpu_percent.toFixed(1) + '%'],
    ['p50 ms', 'median handler time, ms on the modelled CPU', (o) => (o.p50_us / 1000).toFixed(1)],
    ['p90 ms', '90th percentile, ms', (o) => (o.p90_us / 1000).toFixed(1)],
    ['p99 ms', '99th percentile, ms', (o) => (o.p99_us / 1000).toFixed(1)],
    ['skipped', 'images it was too busy for', (o) => String(o.images_skipped)],
    ['underruns', '8 ms frames its effector buffers ran dry', (o) => String(o.effector_underruns)],
  ];
  function updateCpu() {
    const robots = snapshot.robots.filter((r) => r.cpu);
    const section = el('cpu');
    section.hidden = robots.length === 0;
    const tables = el('cpu-tables');
    tables.textContent = '';
    for (const robot of robots) {
      const table = document.createElement('table');
      table.className = 'cpu';
      table.dataset.robot = String(robot.id);
      const caption = table.createCaption();
      caption.textContent = robot.name + ' (' + robot.team + '): --cpu ' + robot.cpu.model +
        ', factor ' + robot.cpu.factor + ', ' + robot.cpu.virtual_s.toFixed(1) + ' s' +
        (robot.cpu.last ? ', the end of its run' : '');
      const head = table.createTHead().insertRow();
      for (const [name, title] of CPU_COLUMNS) {
        const th = document.createElement('th');
        th.textContent = name;
        th.title = title;
        head.append(th);
      }
      const body = table.createTBody();
      for (const object of robot.cpu.objects) {
        const row = body.insertRow();
        for (const [name, , value] of CPU_COLUMNS) {
          const cell = row.insertCell();
          cell.textContent = value(object);
          cell.dataset.column = name;
        }
      }
      tables.append(table);
    }
  }

  function updatePanel() {
    const robot = snapshot && snapshot.robots.find((r) => r.id === selectedId);
    if (!robot) {
      el('selected').textContent = 'Click a robot to see its camera.';
      el('network').textContent = '';
      el('camera').hidden = true;
      return;
    }
    el('selected').textContent = robot.name + ' (id ' + robot.id + ', ' + robot.team +
      '): x ' + robot.x.toFixed(0) + ' mm, y ' + robot.y.toFixed(0) + ' mm, heading ' +
      (robot.heading * 180 / Math.PI).toFixed(0) + '\u00b0, head ' +
      ((robot.head_pan || 0) * 180 / Math.PI).toFixed(0) + '\u00b0';
    // Its network: the radio's counts, and its ports as links (a robot's W3AIBO page, say).
    const net = el('network');
    net.textContent = '';
    if (robot.radio) {
      net.append('radio: ' + robot.radio.sent + ' sent, ' + robot.radio.received +
        ' received, ' + robot.radio.lost + ' lost');
    }
    for (const port of robot.ports || []) {
      net.append(document.createElement('br'));
      if (port.protocol === 'tcp') {
        const a = document.createElement('a');
        a.href = 'http://' + location.hostname + ':' + port.host + '/';
        a.target = '_blank';
        a.textContent = 'tcp ' + port.robot + ' \u2192 ' + location.hostname + ':' + port.host;
        net.append(a);
      } else {
        net.append('udp ' + port.robot + ' \u2192 ' + location.hostname + ':' + port.host);
      }
    }
    el('camera').hidden = false;
  }

  // The camera image the robot sends on request; refreshed while it is selected.
  let cameraTimer = null;
  function requestCamera() {
    if (selectedId === null || mode === 'replay') return;
    el('camera-image').src = '/camera/' + selectedId + '.png?t=' + Date.now();
  }
  el('camera-image').addEventListener('load', () => {
    el('camera-image').hidden = false;
    el('camera-note').textContent = 'The camera image the robot sent on request (render, ' +
      'CMOS image, colour classes).';
  });
  el('camera-image').addEventListener('error', () => {
    el('camera-image').hidden = true;
    el('camera-note').textContent = mode === 'replay'
      ? 'No camera images in a replay.'
      : 'No camera image from this robot (the world host asks the robot for one).';
  });

  function select(id) {
    selectedId = id;
    if (cameraTimer) clearInterval(cameraTimer);
    cameraTimer = null;
    if (id !== null) {
      requestCamera();
      cameraTimer = setInterval(requestCamera, 500);
    }
    updatePanel();
    draw();
  }

  function send(command) {
    if (socket && socket.readyState === WebSocket.OPEN) socket.send(JSON.stringify(command));
  }

  el('pause').addEventListener('click', () => {
    send({ cmd: snapshot && snapshot.paused ? 'resume' : 'pause' });
  });
  el('step').addEventListener('click', () => send({ cmd: 'step' }));
  el('speed').addEventListener('input', () => {
    const factor = Math.pow(2, Number(el('speed').value));
    el('speed-value').textContent = factor.toFixed(2) + 'x';
    send({ cmd: 'speed', value: factor });
  });

  // ---- Picking and dragging ----

  function hitRobot(w) {
    if (!snapshot) return null;
    const slack = 4 / view.scale;  // a few pixels around the rectangle
    for (let i = snapshot.robots.length - 1; i >= 0; --i) {
      const r = snapshot.robots[i];
      const dx = w.x - r.x;
      const dy = w.y - r.y;
      const along = dx * Math.cos(r.heading) + dy * Math.sin(r.heading);
      const across = -dx * Math.sin(r.heading) + dy * Math.cos(r.heading);
      if (Math.abs(along) <= r.length / 2 + slack && Math.abs(across) <= r.width / 2 + slack) {
        return r;
      }
    }
    return null;
  }

  function hitBall(w) {
    if (!snapshot) return false;
    const reach = Math.max(field.ball_radius, 8 / view.scale) * 1.3;
    return Math.hypot(w.x - snapshot.ball.x, w.y - snapshot.ball.y) <= reach;
  }

  canvas.addEventListener('mousedown', (event) => {
    const w = worldFromClient(event.clientX, event.clientY);
    const start = { px: event.clientX, py: event.clientY, wx: w.x, wy: w.y, moved: false };
    if (hitBall(w)) {
      drag = Object.assign(start, { kind: 'ball' });
    } else {
      const robot = hitRobot(w);
      drag = robot ? Object.assign(start, { kind: 'robot', id: robot.id }) : null;
      if (!robot) select(null);
    }
    event.preventDefault();
  });

  window.addEventListener('mousemove', (event) => {
    const w = worldFromClient(event.clientX, event.clientY);
    canvas.className = hitBall(w) || hitRobot(w) ? 'grab' : '';
    if (!drag) return;
    if (Math.hypot(event.clientX - drag.px, event.clientY - drag.py) > DRAG_THRESHOLD_PX) {
      drag.moved = mode === 'live';
    }
    drag.wx = w.x;
    drag.wy = w.y;
    draw();
  });

  window.addEventListener('mouseup', (event) => {
    if (!drag) return;
    const done = drag;
    drag = null;
    const w = worldFromClient(event.clientX, event.clientY);
    if (!done.moved) {
      if (done.kind === 'robot') select(done.id);
      draw();
      return;
    }
    if (done.kind === 'ball') {
      send({ cmd: 'place_ball', x: w.x, y: w.y });
    } else {
      send({ cmd: 'place_robot', id: done.id, x: w.x, y: w.y });
    }
    draw();
  });

  // ---- Live: the WebSocket ----

  function connect() {
    const url = (location.protocol === 'https:' ? 'wss://' : 'ws://') + location.host + '/ws';
    socket = new WebSocket(url);
    socket.addEventListener('message', (event) => {
      let message;
      try {
        message = JSON.parse(event.data);
      } catch (e) {
        return;
      }
      if (message.type === 'snapshot') {
        snapshot = message;
        ++framesReceived;
        updateStatus();
        draw();
      } else if (message.type === 'error') {
        showMessage(message.message);
      } else if (message.type === 'ok') {
        showMessage('');
      }
    });
    socket.addEventListener('close', () => {
      el('mode').textContent = 'disconnected';
      el('mode').className = 'badge paused';
      setTimeout(connect, 1000);
    });
  }

  // ---- Replay: the recording, played here ----

  const replay = { frames: [], index: 0, playing: false, timer: null };

  function showFrame(index) {
    replay.index = Math.max(0, Math.min(index, replay.frames.length - 1));
    snapshot = replay.frames[replay.index];
    el('replay-slider').value = String(replay.index);
    const t0 = replay.frames[0].t_ms;
    el('replay-time').textContent = ((snapshot.t_ms - t0) / 1000).toFixed(1) + ' s / ' +
      ((replay.frames[replay.frames.length - 1].t_ms - t0) / 1000).toFixed(1) + ' s';
    updateStatus();
    draw();
  }

  function playNext() {
    if (!replay.playing) return;
    if (replay.index + 1 >= replay.frames.length) {
      setPlaying(false);
      return;
    }
    const gap = replay.frames[replay.index + 1].t_ms - replay.frames[replay.index].t_ms;
    const factor = Number(el('replay-speed').value);
    replay.timer = setTimeout(() => {
      showFrame(replay.index + 1);
      playNext();
    }, Math.max(0, gap / factor));
  }

  function setPlaying(playing) {
    replay.playing = playing;
    el('replay-play').textContent = playing ? 'Pause' : 'Play';
    clearTimeout(replay.timer);
    if (playing) {
      if (replay.index + 1 >= replay.frames.length) showFrame(0);
      playNext();
    }
  }

  function startReplay() {
    el('controls').hidden = true;
    el('replay-controls').hidden = false;
    fetch('/recording.jsonl').then((r) => r.text()).then((text) => {
      replay.frames = text.split('\n').filter((l) => l.trim()).map((l) => JSON.parse(l));
      if (replay.frames.length === 0) {
        el('mode').textContent = 'empty recording';
        return;
      }
      el('replay-slider').max = String(replay.frames.length - 1);
      showFrame(0);
    });
    el('replay-play').addEventListener('click', () => setPlaying(!replay.playing));
    el('replay-slider').addEventListener('input', () => {
      showFrame(Number(el('replay-slider').value));
    });
  }

  // ---- Start ----

  layout();
  drawField();
  fetch('/info').then((r) => r.json()).then((info) => {
    field = Object.assign(field, info.field);
    mode = info.mode;
    layout();
    draw();
    if (mode === 'replay') startReplay(); else connect();
  }).catch(() => connect());

  // For tests: where the page draws each robot and the ball, in page (client) pixels.
  window.__monitor = {
    snapshot: () => snapshot,
    mode: () => mode,
    framesReceived: () => framesReceived,
    replayFrames: () => replay.frames.length,
    selected: () => selectedId,
    // The CPU tables as the page shows them: {robot id: [[cell, ...] per object]}.
    cpuTables: () => {
      const out = {};
      for (const table of document.querySelectorAll('table.cpu')) {
        out[table.dataset.robot] = Array.from(table.tBodies[0].rows).map((row) =>
          Array.from(row.cells).map((c) => c.textContent));
      }
      return out;
    },
    robotsOnScreen: () => (snapshot ? snapshot.robots : []).map((r) => {
      const p = clientFromWorld(r.x, r.y);
      return { id: r.id, name: r.name, team: r.team, x: p.x, y: p.y, wx: r.x, wy: r.y };
    }),
    ballOnScreen: () => (snapshot ? clientFromWorld(snapshot.ball.x, snapshot.ball.y) : null),
    worldFromClient: worldFromClient,
    clientFromWorld: clientFromWorld,
    // The colour drawn at a page pixel, [r, g, b].
    pixelAtClient: (cx, cy) => {
      const p = canvasFromClient(cx, cy);
      const d = ctx.getImageData(Math.round(p.x), Math.round(p.y), 1, 1).data;
      return [d[0], d[1], d[2]];
    },
  };
})();
