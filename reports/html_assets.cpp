// The style sheet and script of index.html, inlined so the report opens offline as one file.
// The script reads everything from the DOM: no data is embedded in it, so nothing from a driver
// or a results file can ever reach script context.
#include <string>

#include "reports/html_parts.hpp"

namespace glassay::reports::html {

std::string_view styleSheet() {
    return R"css(
:root {
  --bg: #f5f6f8; --panel: #ffffff; --border: #d9dde3; --text: #1f2328; --muted: #5f6b7a;
  --code-bg: #f0f2f5; --accent: #2f5fa7;
  --pass: #1a7f37; --pass-bg: #dcf5e3; --fail: #cf222e; --fail-bg: #ffe6e4;
  --crash: #7a1f7f; --crash-bg: #f5e4f6; --timeout: #c45500; --timeout-bg: #ffeedd;
  --warn: #9a6700; --warn-bg: #fff4c2; --skip: #6e7781; --skip-bg: #eceff2;
  /* The gate's statuses: expected failures muted (known, not news), an unexpected pass bright
     teal (it fails the gate, but is good news), flakes amber and striped so that they never
     read as warn or timeout. */
  --expected_fail: #8e6464; --expected_fail-bg: #f2eaea;
  --unexpected_pass: #00838f; --unexpected_pass-bg: #d9f4f6;
  --known_flake: #a47a1c; --known_flake-bg: #f8eed6; --flake: #e39400; --flake-bg: #fff1d6;
}
* { box-sizing: border-box; }
[hidden] { display: none !important; }
html { background: var(--bg); color: var(--text); }
body {
  margin: 0; font: 14px/1.5 system-ui, -apple-system, "Segoe UI", Roboto, "Helvetica Neue",
  Arial, sans-serif;
}
code, pre, .mono { font-family: ui-monospace, "SFMono-Regular", "DejaVu Sans Mono", Menlo,
  Consolas, monospace; font-size: 12.5px; }
a { color: var(--accent); }
h1, h2, h3 { margin: 0; font-weight: 600; }
h2 { font-size: 16px; margin-bottom: 12px; }
.top {
  display: flex; align-items: center; gap: 20px; padding: 16px 28px;
  background: #24292f; color: #f6f8fa;
}
.brand { font-weight: 700; letter-spacing: .04em; font-size: 18px; }
.headline { flex: 1; min-width: 0; }
.headline h1 { font-size: 18px; }
.headline .sub { margin: 2px 0 0; color: #c9d1d9; overflow-wrap: anywhere; }
.verdict { padding: 6px 14px; border-radius: 6px; font-weight: 700; color: #fff; }
main { max-width: 1400px; margin: 0 auto; padding: 20px 28px 40px; }
.panel {
  background: var(--panel); border: 1px solid var(--border); border-radius: 8px;
  padding: 16px 20px; margin-bottom: 18px;
}
.tiles { display: flex; flex-wrap: wrap; gap: 10px; margin-bottom: 14px; }
.tile {
  min-width: 96px; padding: 8px 12px; border: 1px solid var(--border); border-radius: 6px;
  border-left-width: 5px; display: flex; flex-direction: column;
}
.tile .n { font-size: 22px; font-weight: 600; line-height: 1.2; }
.tile .label { color: var(--muted); font-size: 12px; text-transform: uppercase; }
.tile.zero { opacity: .55; }
.facts { display: grid; grid-template-columns: max-content 1fr; gap: 4px 16px; margin: 0; }
.facts dt { color: var(--muted); }
.facts dd { margin: 0; overflow-wrap: anywhere; }
.failing { margin: 12px 0 0; }
.failing a { margin-right: 10px; }
table { border-collapse: collapse; }
th, td { text-align: left; padding: 4px 10px; border-bottom: 1px solid var(--border); }
thead th { color: var(--muted); font-weight: 600; font-size: 12px; text-transform: uppercase; }
.matrix td, .matrix thead th:not(:first-child) { text-align: center; min-width: 72px; }
.matrix td.zero { color: #b4bcc6; }
.matrix td.total { font-weight: 600; }
.kv { margin: 0; }
.kv caption { text-align: left; font-weight: 600; padding: 0 0 4px; color: var(--muted);
  font-size: 12px; text-transform: uppercase; }
.kv td:last-child { font-family: ui-monospace, "DejaVu Sans Mono", monospace; font-size: 12.5px;
  overflow-wrap: anywhere; }
.figures { display: flex; flex-wrap: wrap; gap: 16px; margin: 12px 0; align-items: flex-start; }
.grid-table caption { text-align: left; font-weight: 600; padding: 0 0 4px; color: var(--muted);
  font-size: 12px; text-transform: uppercase; }
.grid-table td { font-family: ui-monospace, "DejaVu Sans Mono", monospace; font-size: 12.5px; }
.plot-figure { margin: 0; max-width: 520px; }
.plot-figure figcaption { font-weight: 600; font-size: 12.5px; margin: 0 0 4px; }
svg.plot { background: #fff; border: 1px solid var(--border); max-width: 100%; height: auto; }
svg.plot text { font: 11px system-ui, sans-serif; fill: #333; }
svg.plot .grid { stroke: #e3e7ec; stroke-width: 1; }
svg.plot .frame { fill: none; stroke: #8a949e; stroke-width: 1; }
.legend { list-style: none; padding: 0; margin: 4px 0; display: flex; flex-wrap: wrap; gap: 4px 14px;
  font-size: 12px; }
h3.sub { font-size: 13px; color: var(--muted); text-transform: uppercase; margin: 16px 0 6px; }
.extensions { columns: 3 280px; padding: 0; margin: 8px 0 0; list-style: none; }
.extensions li { break-inside: avoid; }
details > summary { cursor: pointer; }
.toolbar {
  display: flex; flex-wrap: wrap; gap: 10px 16px; align-items: center; margin-bottom: 14px;
  padding-bottom: 12px; border-bottom: 1px solid var(--border);
}
.toolbar input[type="search"] {
  padding: 5px 9px; border: 1px solid var(--border); border-radius: 6px; min-width: 240px;
  font: inherit;
}
.toolbar .chip { display: inline-flex; align-items: center; gap: 4px; cursor: pointer; }
.toolbar .shown { color: var(--muted); margin-left: auto; }
button, select {
  font: inherit; padding: 3px 9px; border: 1px solid var(--border); border-radius: 6px;
  background: #f6f8fa; cursor: pointer;
}
button[aria-pressed="true"] { background: #24292f; color: #fff; border-color: #24292f; }
.case { border: 1px solid var(--border); border-left-width: 5px; border-radius: 6px;
  margin-bottom: 12px; background: var(--panel); }
.case > summary {
  display: flex; flex-wrap: wrap; align-items: center; gap: 6px 12px; padding: 8px 12px;
  list-style: none;
}
.case > summary::-webkit-details-marker { display: none; }
.case > summary::before { content: "\25B8"; color: var(--muted); }
.case[open] > summary::before { content: "\25BE"; }
.case-id { font-size: 14px; font-family: ui-monospace, "DejaVu Sans Mono", monospace;
  overflow-wrap: anywhere; }
.case .feature, .case .duration { color: var(--muted); }
.case .duration { margin-left: auto; }
.case-body { padding: 0 16px 14px 28px; }
.description { margin: 0 0 8px; }
.message {
  margin: 0 0 12px; padding: 8px 10px; background: var(--code-bg); border-radius: 6px;
  white-space: pre-wrap; overflow-wrap: anywhere;
}
.timing { color: var(--muted); font-size: 12px; margin: 8px 0 0; }
.tables { display: flex; flex-wrap: wrap; gap: 12px 32px; align-items: flex-start; }
.images { margin-top: 12px; }
.zoom { display: flex; gap: 4px; align-items: center; color: var(--muted); margin-bottom: 8px; }
.figures { display: flex; flex-wrap: wrap; gap: 14px; align-items: flex-start; overflow-x: auto; }
figure { margin: 0; }
figcaption { color: var(--muted); font-size: 12px; margin-top: 3px; }
/* As wide as its image and never wider, so that the images of a case stay evenly spaced. */
figcaption .what { display: block; width: 0; min-width: 100%; }
img.artifact {
  display: block; box-sizing: content-box; max-width: none; cursor: zoom-in;
  border: 1px solid var(--border);  /* outside the size: zoomed pixels stay whole */
  image-rendering: crisp-edges; image-rendering: pixelated;
  background: repeating-conic-gradient(#d0d4da 0% 25%, #ffffff 0% 50%) 50% / 16px 16px;
}
.placeholder { padding: 24px; border: 1px dashed var(--border); color: var(--muted); }
.files { margin: 10px 0 0; padding-left: 18px; }
.badge {
  display: inline-block; min-width: 58px; text-align: center; padding: 1px 8px;
  border-radius: 10px; font-size: 12px; font-weight: 600; text-transform: uppercase; color: #fff;
  white-space: nowrap;
}
.empty { color: var(--muted); }
.gate-verdict {
  margin: 0 0 12px; padding: 8px 12px; border-radius: 6px; font-weight: 600;
  background: var(--status-bg); color: var(--status); border-left: 5px solid var(--status);
}
.first-look {
  margin: 0 0 16px; padding: 10px 14px; border-radius: 6px; font-size: 15px; font-weight: 600;
  background: var(--status-bg); border-left: 5px solid var(--status); overflow-wrap: anywhere;
}
.gate-group { margin-top: 16px; }
.gate-group h3 { font-size: 14px; display: inline; }
.gate-group .count { color: var(--muted); font-weight: 400; }
.gate-note { color: var(--muted); margin: 2px 0 8px; }
.gate-flakes {
  border: 2px solid var(--flake); border-radius: 8px; padding: 10px 14px;
  background: var(--flake-bg);
}
.gate-list { list-style: none; padding: 0; margin: 0; }
.gate-item {
  padding: 6px 10px; margin-bottom: 6px; border-left: 4px solid var(--status);
  border-radius: 4px; background: var(--status-bg); overflow-wrap: anywhere;
}
.gate-flakes .gate-item { background: var(--panel); }
.gate-list.compact .gate-item { background: none; padding: 2px 8px; margin-bottom: 2px; }
.gate-id { font-family: ui-monospace, "DejaVu Sans Mono", monospace; font-weight: 600; }
.gate-why { margin-top: 2px; }
.gate-baseline, .gate-message { color: var(--muted); font-size: 12.5px; }
.gate-rest > summary { margin-bottom: 6px; }
.gate-box {
  margin: 0 0 12px; padding: 8px 10px; border: 1px solid var(--border); border-radius: 6px;
  border-left: 4px solid var(--status, var(--border));
}
.gate-box p { margin: 0 0 4px; overflow-wrap: anywhere; }
.attempts { margin-top: 6px; }
.attempts caption { text-align: left; font-weight: 600; color: var(--muted); font-size: 12px;
  text-transform: uppercase; padding-bottom: 2px; }
.attempts td:last-child { overflow-wrap: anywhere; }
.gate-setup { margin-bottom: 8px; }
.gate-rule { font-size: 12.5px; margin-top: 2px; }
.gate-rule .badge { min-width: 0; }
/* A case's rules: compact, each row's left edge in its status's colour. */
table.rules { margin: 0 0 12px; font-size: 12.5px; }
table.rules caption { text-align: left; font-weight: 600; color: var(--muted); font-size: 12px;
  text-transform: uppercase; padding-bottom: 2px; }
table.rules td { padding: 2px 10px; vertical-align: top; overflow-wrap: anywhere; }
table.rules td:first-child { border-left: 4px solid var(--status); white-space: nowrap; }
.regressions {
  margin: 0 0 12px; padding: 8px 12px; border-radius: 6px; font-weight: 600;
  background: var(--status-bg); color: var(--status); border-left: 5px solid var(--status);
}
.regressions ul { margin: 4px 0 0; font-weight: 400; color: var(--text); }
ul.plain { list-style: none; padding: 0; margin: 0; }
.shards td { overflow-wrap: anywhere; }
footer { text-align: center; color: var(--muted); padding: 0 0 30px; }
.status-pass { --status: var(--pass); --status-bg: var(--pass-bg); }
.status-fail { --status: var(--fail); --status-bg: var(--fail-bg); }
.status-crash { --status: var(--crash); --status-bg: var(--crash-bg); }
.status-timeout { --status: var(--timeout); --status-bg: var(--timeout-bg); }
.status-warn { --status: var(--warn); --status-bg: var(--warn-bg); }
.status-skip { --status: var(--skip); --status-bg: var(--skip-bg); }
.status-expected_fail { --status: var(--expected_fail); --status-bg: var(--expected_fail-bg); }
.status-unexpected_pass {
  --status: var(--unexpected_pass); --status-bg: var(--unexpected_pass-bg); }
.status-known_flake { --status: var(--known_flake); --status-bg: var(--known_flake-bg); }
.status-flake { --status: var(--flake); --status-bg: var(--flake-bg); }
.badge, .verdict { background: var(--status, var(--skip)); }
.badge.status-flake, .badge.status-known_flake, .verdict.status-flake {
  background: repeating-linear-gradient(135deg, var(--status) 0 6px, #00000026 6px 9px),
  var(--status);
}
.badge.status-flake, .verdict.status-flake { color: #2b1a00; }
.case.status-flake, .case.status-known_flake { border-left-style: dashed; }
.tile, .case { border-left-color: var(--status, var(--border)); }
.matrix td.count { background: var(--status-bg); color: var(--status); font-weight: 600; }
/* The table by API: each cell a summary in its status's colours, linking to the API's table. */
.matrix thead th.api { text-transform: none; }
.matrix thead th.api abbr { text-decoration: none; }
.matrix td.cell { background: var(--status-bg); font-weight: 600; white-space: nowrap; }
.matrix td.cell a { color: var(--status); text-decoration: none; }
.matrix td.zero a { color: inherit; text-decoration: none; }
.matrix td a:hover { text-decoration: underline; }
.matrix tr.all th, .matrix tr.all td { border-top: 2px solid var(--border); }
)css";
}

namespace {

// First, so that an error anywhere later is recorded on <body> for the browser test to see.
constexpr std::string_view kOnError = R"js(
window.onerror = function (message, source, line, column) {
  var body = document.body;
  var entry = String(message) + (line ? ' (line ' + line + ':' + column + ')' : '');
  if (body) body.dataset.scriptErrors = body.dataset.scriptErrors
      ? body.dataset.scriptErrors + ' | ' + entry : entry;
  return false;
};
)js";

// Per image group: the zoom buttons pick a level, a click on an image steps to the next one.
constexpr std::string_view kZoom = R"js(
  var ZOOMS = [1, 2, 4, 8];
  function setZoom(images, zoom) {
    images.dataset.zoom = String(zoom);
    images.querySelectorAll('img.artifact').forEach(function (img) {
      img.width = Number(img.dataset.w) * zoom;
      img.height = Number(img.dataset.h) * zoom;
    });
    images.querySelectorAll('button[data-zoom]').forEach(function (button) {
      button.setAttribute('aria-pressed', String(Number(button.dataset.zoom) === zoom));
    });
  }
  document.querySelectorAll('.images').forEach(function (images) {
    images.dataset.initialZoom = images.dataset.zoom || '1';
    setZoom(images, Number(images.dataset.initialZoom));
    images.addEventListener('click', function (event) {
      var target = event.target;
      if (target.matches('button[data-zoom]')) {
        setZoom(images, Number(target.dataset.zoom));
      } else if (target.matches('img.artifact')) {
        var next = ZOOMS[(ZOOMS.indexOf(Number(images.dataset.zoom)) + 1) % ZOOMS.length];
        setZoom(images, next);
      }
    });
  });
)js";

constexpr std::string_view kIndex = R"js(
  var cases = Array.prototype.slice.call(document.querySelectorAll('details.case'));
  var toolbar = document.getElementById('toolbar');
  var text = document.getElementById('filter-text');
  var statusBoxes = Array.prototype.slice.call(toolbar.querySelectorAll('input[data-status]'));
  var shown = document.getElementById('shown');

  function applyFilter() {
    var query = text.value.trim().toLowerCase();
    var allowed = {};
    statusBoxes.forEach(function (box) { allowed[box.dataset.status] = box.checked; });
    var count = 0;
    cases.forEach(function (item) {
      var visible = allowed[item.dataset.status] !== false &&
          (query === '' || item.textContent.toLowerCase().indexOf(query) >= 0);
      item.hidden = !visible;
      if (visible) count += 1;
    });
    shown.textContent = count + ' of ' + cases.length + ' cases shown';
  }
  text.addEventListener('input', applyFilter);
  statusBoxes.forEach(function (box) { box.addEventListener('change', applyFilter); });

  document.getElementById('global-zoom').addEventListener('change', function (event) {
    var zoom = Number(event.target.value);  // 0: back to each case's initial zoom
    document.querySelectorAll('.images').forEach(function (images) {
      setZoom(images, zoom || Number(images.dataset.initialZoom));
    });
  });
  document.getElementById('expand-all').addEventListener('click', function () {
    cases.forEach(function (item) { item.open = true; });
  });
  document.getElementById('collapse-all').addEventListener('click', function () {
    cases.forEach(function (item) { item.open = false; });
  });

  // A link from the gate's view opens the case it points at, even when collapsed or filtered.
  function openTarget() {
    var target = location.hash ? document.getElementById(location.hash.slice(1)) : null;
    if (target && target.matches('details.case')) {
      target.hidden = false;
      target.open = true;
    }
  }
  window.addEventListener('hashchange', openTarget);

  applyFilter();
  openTarget();
  toolbar.hidden = false;
)js";

// The matrix page: a link to #<anchor> inside a collapsed feature block opens that block.
constexpr std::string_view kOpenLinked = R"js(
  function openLinked() {
    var target = location.hash ? document.getElementById(location.hash.slice(1)) : null;
    for (var node = target; node; node = node.parentElement) {
      if (node.tagName === 'DETAILS') node.open = true;
    }
  }
  window.addEventListener('hashchange', openLinked);
  openLinked();
)js";

constexpr std::string_view kReady = R"js(
  document.body.dataset.ready = '1';
})();
)js";

}  // namespace

std::string_view matrixScript() {
    static const std::string text = std::string(kOnError) + "(function () {\n  'use strict';" +
                                    std::string(kOpenLinked) + std::string(kReady);
    return text;
}

std::string_view script() {
    static const std::string text = std::string(kOnError) + "(function () {\n  'use strict';" +
                                    std::string(kZoom) + std::string(kIndex) + std::string(kReady);
    return text;
}

std::string_view compareScript() {
    static const std::string text = std::string(kOnError) + "(function () {\n  'use strict';" +
                                    std::string(kZoom) + std::string(kReady);
    return text;
}

}  // namespace glassay::reports::html
