"""Self-contained HTML pages for symnum's reports (``symnum reproduce --html``, ``symnum prove --html``).

One stylesheet and one small sorting script inlined in every page: nothing is fetched at view time, so a
report folder can be mailed, archived or opened offline. Verdicts and statuses get one colour each,
wherever they appear.

Examples
--------
>>> html = page("demo", table(["name", "status"], [["pappus", status_cell("proved")]]))
>>> html.startswith("<!DOCTYPE html>"), 'class="status good">proved' in html
(True, True)
"""

import html as _html

#: status or verdict -> CSS class (colour); anything else is shown neutral
COLOURS = {
    "pass": "good", "proved": "good",
    "fail": "bad", "disproved": "bad", "error": "bad",
    "expected_difference": "warn", "timeout": "warn", "unknown": "neutral",
}  # fmt: skip

_CSS = """
body { font-family: system-ui, -apple-system, "Segoe UI", sans-serif; margin: 2rem auto; max-width: 72rem;
       padding: 0 1rem; color: #1d2327; line-height: 1.45; }
h1 { font-size: 1.6rem; } h2 { font-size: 1.25rem; margin-top: 2rem; } h3 { font-size: 1.05rem; }
table { border-collapse: collapse; margin: 0.8rem 0; font-size: 0.9rem; }
th, td { border: 1px solid #d0d7de; padding: 0.25rem 0.5rem; text-align: left; vertical-align: top; }
th { background: #f3f5f7; cursor: pointer; user-select: none; }
th.sorted-asc::after { content: " \\25B2"; } th.sorted-desc::after { content: " \\25BC"; }
tr.failed td { background: #ffe9e9; }
.status { font-weight: 600; border-radius: 0.25rem; padding: 0 0.3rem; }
.good { color: #116329; } .bad { color: #b42318; } .warn { color: #9a6700; } .neutral { color: #57606a; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.summary span { margin-right: 1.2rem; font-size: 1.05rem; }
pre { background: #f6f8fa; padding: 0.6rem; overflow-x: auto; font-size: 0.85rem; }
figure { margin: 1rem 0; } figure img { max-width: 32rem; border: 1px solid #d0d7de; }
figcaption { font-size: 0.85rem; color: #57606a; }
.meta { color: #57606a; font-size: 0.85rem; }
"""

# click a header to sort its table by that column (numbers numerically); no library, no network
_JS = """
document.querySelectorAll("table.sortable").forEach(function (table) {
  table.querySelectorAll("th").forEach(function (th, col) {
    th.addEventListener("click", function () {
      var body = table.tBodies[0], rows = Array.prototype.slice.call(body.rows);
      var asc = !th.classList.contains("sorted-asc");
      table.querySelectorAll("th").forEach(function (h) { h.classList.remove("sorted-asc", "sorted-desc"); });
      th.classList.add(asc ? "sorted-asc" : "sorted-desc");
      rows.sort(function (a, b) {
        var x = a.cells[col].getAttribute("data-sort") || a.cells[col].textContent;
        var y = b.cells[col].getAttribute("data-sort") || b.cells[col].textContent;
        var nx = parseFloat(x), ny = parseFloat(y);
        var c = (!isNaN(nx) && !isNaN(ny)) ? nx - ny : x.localeCompare(y);
        return asc ? c : -c;
      });
      rows.forEach(function (r) { body.appendChild(r); });
    });
  });
});
"""


def esc(text):
    """HTML-escape any value's text."""
    return _html.escape(str(text), quote=True)


class Raw(str):
    """Markup that :func:`table` inserts as it is (already escaped)."""


def status_cell(status):
    """A status or verdict, coloured (markup)."""
    return Raw(f'<span class="status {COLOURS.get(status, "neutral")}">{esc(status)}</span>')


def link(href, text):
    return Raw(f'<a href="{esc(href)}">{esc(text)}</a>')


def table(headers, rows, *, sortable=True, row_classes=None, numeric=()):
    """An HTML table; cells are escaped unless they are :class:`Raw`. `numeric`: column indexes shown
    right-aligned (and sorted as numbers)."""
    head = "".join(f"<th>{esc(h)}</th>" for h in headers)
    body = []
    for i, row in enumerate(rows):
        cls = f' class="{esc(row_classes[i])}"' if row_classes and row_classes[i] else ""
        cells = []
        for j, c in enumerate(row):
            text = c if isinstance(c, Raw) else esc(c)
            cells.append(f'<td class="num">{text}</td>' if j in numeric else f"<td>{text}</td>")
        body.append(f"<tr{cls}>{''.join(cells)}</tr>")
    cls = ' class="sortable"' if sortable else ""
    return f"<table{cls}><thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table>"


def page(title, body, *, subtitle=""):
    """A whole page: inlined style and sorting script, no outside resource."""
    sub = f'<p class="meta">{esc(subtitle)}</p>' if subtitle else ""
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        '<meta name="viewport" content="width=device-width, initial-scale=1">'
        f"<title>{esc(title)}</title><style>{_CSS}</style></head>"
        f"<body><h1>{esc(title)}</h1>{sub}{body}<script>{_JS}</script></body></html>\n"
    )


def slug(text):
    """A file-name-safe version of an id or a theorem name."""
    keep = "".join(c if c.isalnum() or c in "-_." else "-" for c in str(text))
    return keep.strip("-.") or "page"


__all__ = ["COLOURS", "Raw", "esc", "link", "page", "slug", "status_cell", "table"]
