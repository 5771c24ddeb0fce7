// tidyscene report: selection, detail panel, zoom and pan. No network, no innerHTML:
// every string from the plan (model replies included) is written with textContent.
(function () {
  "use strict";
  var D = JSON.parse(document.getElementById("data").textContent);
  var O = D.objects, N = D.names;
  var panel = document.getElementById("detail");
  var svg = document.getElementById("plan");
  var SVGNS = "http://www.w3.org/2000/svg";

  function el(tag, cls, text) {
    var e = document.createElement(tag);
    if (cls) e.className = cls;
    if (text !== undefined && text !== null) e.textContent = String(text);
    return e;
  }
  function pretty(s) { return String(s).replace(/_/g, " "); }
  function fmt(x) { return (typeof x === "number") ? (Math.round(x * 10) / 10).toString() : String(x); }
  function link(id) {
    var a = el("a", "go", N[id] || id);
    a.href = "#";
    a.title = id;
    a.addEventListener("click", function (ev) { ev.preventDefault(); select(id); });
    return a;
  }
  function section(title) { panel.appendChild(el("h3", null, title)); }
  function para(children) {
    var p = el("p");
    children.forEach(function (c) { p.appendChild(typeof c === "string" ? document.createTextNode(c) : c); });
    return p;
  }
  function dl(rows) {
    var d = el("dl");
    rows.forEach(function (r) {
      if (r[1] === undefined || r[1] === null || r[1] === "") return;
      d.appendChild(el("dt", null, r[0]));
      var dd = el("dd");
      if (r[1] instanceof Node) dd.appendChild(r[1]); else dd.textContent = String(r[1]);
      d.appendChild(dd);
    });
    return d;
  }
  function byId(root, id) {
    return root.querySelectorAll('[data-id="' + CSS.escape(id) + '"]');
  }
  function centre(node) {
    var b = node.getBBox();
    return [b.x + b.width / 2, b.y + b.height / 2];
  }

  function badges(o) {
    var g = document.getElementById("badges");
    while (g.firstChild) g.removeChild(g.firstChild);
    if (!o.move) return;
    o.move.ranking.forEach(function (r, i) {
      var shape = byId(svg, r.id)[0];
      if (!shape) return;
      shape.classList.add("rel");
      var c = centre(shape);
      var b = document.createElementNS(SVGNS, "g");
      b.setAttribute("class", "badge");
      var circ = document.createElementNS(SVGNS, "circle");
      circ.setAttribute("cx", c[0]); circ.setAttribute("cy", c[1] - 12); circ.setAttribute("r", 7);
      var t = document.createElementNS(SVGNS, "text");
      t.setAttribute("x", c[0]); t.setAttribute("y", c[1] - 8.5);
      t.textContent = String(i + 1);
      b.appendChild(circ); b.appendChild(t); g.appendChild(b);
    });
  }

  function show(id) {
    var o = O[id];
    while (panel.firstChild) panel.removeChild(panel.firstChild);
    panel.dataset.id = id;
    panel.appendChild(el("h2", "category", pretty(o.category)));
    panel.appendChild(el("div", "id", id));
    var tags = el("p");
    tags.appendChild(el("span", "tag", o.type));
    if (o.judgement) tags.appendChild(el("span", "tag " + (o.judgement.misplaced ? "bad" : "ok"),
      o.judgement.misplaced ? "misplaced" : "in place"));
    if (o.hidden) tags.appendChild(el("span", "tag", "not drawn: no box"));
    panel.appendChild(tags);
    panel.appendChild(dl([
      ["fine-grained", o.fine], ["room", o.room], ["area", o.area],
      ["rests on", o.on ? link(o.on) : null], ["box", o.box],
    ]));
    if (o.judgement) {
      section("Detection");
      var j = o.judgement;
      var s = el("p");
      s.appendChild(el("span", "score", fmt(j.score)));
      s.appendChild(document.createTextNode(" / 100 for its place on "));
      s.appendChild(j.receptacle ? link(j.receptacle) : document.createTextNode("nothing"));
      panel.appendChild(s);
      if (j.analysis) panel.appendChild(el("div", "analysis", j.analysis));
    }
    if (o.move) {
      var m = o.move;
      section("Planned move");
      panel.appendChild(para([m.from ? link(m.from) : "(nowhere)", " \u2192 ", link(m.to)]));
      var ol = el("ol", "ranking");
      m.ranking.forEach(function (r) {
        var li = el("li", r.id === m.to ? "chosen" : "");
        li.appendChild(link(r.id));
        if (r.score !== null && r.score !== undefined) li.appendChild(document.createTextNode("  " + fmt(r.score)));
        if (m.candidates.indexOf(r.id) >= 0) li.appendChild(el("span", "tag", "top-k"));
        ol.appendChild(li);
      });
      panel.appendChild(el("div", "muted", "Ranking (placement score):"));
      panel.appendChild(ol);
      if (m.analysis) { section("Model's analysis"); panel.appendChild(el("div", "analysis", m.analysis)); }
    }
    if (o.aff) {
      section("Affordance");
      panel.appendChild(dl(Object.keys(o.aff).map(function (k) { return [k, o.aff[k]]; })));
    }
    if (o.semantic) {
      section("Semantic edges");
      var ul = el("ul");
      o.semantic.forEach(function (e) {
        var li = el("li");
        li.appendChild(document.createTextNode(e.dir === "to" ? "\u2192 " : "\u2190 "));
        li.appendChild(link(e.other));
        if (e.text) li.appendChild(document.createTextNode(": " + e.text));
        ul.appendChild(li);
      });
      panel.appendChild(ul);
    }
    if (o.supports) {
      section("Supports");
      var p = el("p");
      o.supports.forEach(function (x, i) { if (i) p.appendChild(document.createTextNode(", ")); p.appendChild(link(x)); });
      panel.appendChild(p);
    }
    if (o.offered) {
      section("Placement scores it received");
      var ul2 = el("ul");
      o.offered.forEach(function (x) {
        var li = el("li", x.chosen ? "chosen" : "");
        li.appendChild(link(x.object));
        li.appendChild(document.createTextNode(": " + fmt(x.score) + (x.chosen ? " (chosen)" : "")));
        ul2.appendChild(li);
      });
      panel.appendChild(ul2);
    }
  }

  function clear() {
    svg.classList.remove("focus");
    document.querySelectorAll(".sel,.rel").forEach(function (n) { n.classList.remove("sel", "rel"); });
    var g = document.getElementById("badges");
    while (g.firstChild) g.removeChild(g.firstChild);
  }

  function select(id) {
    if (!O[id]) return;
    clear();
    document.querySelectorAll('[data-id="' + CSS.escape(id) + '"]').forEach(function (n) {
      if (n !== panel) n.classList.add("sel");
    });
    svg.classList.toggle("focus", !!O[id].move);
    badges(O[id]);
    show(id);
  }
  window.tidysceneSelect = select;

  // ---- clicks, with drag-to-pan that does not count as a click ----------------------------
  var vb = svg.viewBox.baseVal, full = [vb.x, vb.y, vb.width, vb.height];
  var drag = null, moved = false;
  svg.addEventListener("pointerdown", function (ev) {
    drag = { x: ev.clientX, y: ev.clientY, vx: vb.x, vy: vb.y };
    moved = false;
  });
  window.addEventListener("pointermove", function (ev) {
    if (!drag) return;
    var dx = ev.clientX - drag.x, dy = ev.clientY - drag.y;
    if (Math.abs(dx) + Math.abs(dy) > 4) { moved = true; svg.classList.add("dragging"); }
    if (!moved) return;
    var k = vb.width / svg.getBoundingClientRect().width;
    vb.x = drag.vx - dx * k; vb.y = drag.vy - dy * k;
  });
  window.addEventListener("pointerup", function () { drag = null; svg.classList.remove("dragging"); });
  svg.addEventListener("click", function (ev) {
    if (moved) return;
    var t = ev.target.closest("[data-id]");
    if (t) select(t.getAttribute("data-id"));
  });
  svg.addEventListener("wheel", function (ev) {
    ev.preventDefault();
    var r = svg.getBoundingClientRect();
    var k = ev.deltaY > 0 ? 1.15 : 1 / 1.15;
    var w = Math.min(full[2] * 1.5, Math.max(full[2] / 12, vb.width * k));
    var f = w / vb.width;
    var px = vb.x + (ev.clientX - r.left) / r.width * vb.width;
    var py = vb.y + (ev.clientY - r.top) / r.height * vb.height;
    vb.x = px - (px - vb.x) * f; vb.y = py - (py - vb.y) * f;
    vb.width *= f; vb.height *= f;
  }, { passive: false });
  svg.addEventListener("dblclick", function () { vb.x = full[0]; vb.y = full[1]; vb.width = full[2]; vb.height = full[3]; });

  document.querySelectorAll("tr[data-id]").forEach(function (row) {
    function go() { select(row.getAttribute("data-id")); }
    row.addEventListener("click", go);
    row.addEventListener("keydown", function (ev) { if (ev.key === "Enter") go(); });
  });
  document.addEventListener("keydown", function (ev) {
    if (ev.key === "Escape") {
      clear();
      while (panel.firstChild) panel.removeChild(panel.firstChild);
      panel.appendChild(el("p", "muted", "Click an object or receptacle on the plan to see what the model said about it."));
      delete panel.dataset.id;
    }
  });
})();
