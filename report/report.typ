// The PDF of the cyclimb report. `python -m cyclimb.app.pipeline report` copies this template beside
// report.json, which holds every page of the report (each number in it read from a
// pipeline table), and compiles it with typst's embedded fonts. This file only lays the
// pages out; it holds no results.
//
// Markers for the tests (typst query): <report-section> (one per page of the HTML
// book, with the PDF page it starts on), <report-figure> (one per figure),
// <report-image> (one per image drawn) and <report-pages> (the number of pages).

#let doc = json("report.json")
#let meta = doc.meta

#set document(title: meta.title, author: "cyclimb")
#set text(font: "Libertinus Serif", size: 10pt, lang: "en")
#show raw: set text(font: "DejaVu Sans Mono", size: 7pt)
#show link: set text(fill: rgb("#1f4e9c"))
#set par(justify: false)
#set page(
  paper: "a4",
  margin: (x: 1.8cm, y: 2cm),
  numbering: "1 / 1",
  header: context {
    if here().page() > 1 {
      set text(size: 8pt, fill: luma(90))
      [#meta.title #h(1fr) commit #raw(meta.commit.slice(0, calc.min(12, meta.commit.len())))]
    }
  },
)

// Verdict badges: the colours of the HTML's sphinx-design badges.
#let badge-fill = (success: rgb("#d7f0dd"), warning: rgb("#fdf0c9"), danger: rgb("#f8d7da"),
  secondary: luma(228), light: luma(245))
#let verdict-badge(s) = box(inset: (x: 2pt, y: 1pt), outset: (y: 1pt), radius: 2pt,
  fill: badge-fill.at(s.color, default: luma(235)), strong(s.badge))

#let spans(xs) = {
  for s in xs {
    if type(s) == str { s }
    else if "typst" in s { eval(s.typst, mode: "math") }
    else if "ref" in s { link(label(s.ref), s.text) }
    else if "badge" in s { verdict-badge(s) }
    else { s.text }
  }
}
#let cell(c) = if type(c) == str { c } else { spans(c) }

#let missing(what, body) = block(
  width: 100%, inset: 6pt, radius: 2pt, stroke: 0.8pt + rgb("#c77c02"), fill: rgb("#fff6e5"),
)[*Not built: #what.* #body]

// A long table breaks across pages (header repeated); fractional columns fill the text
// width and wrap their cells, so no cell runs into its neighbour.
#let data-table(b) = {
  let shown = b.rows.len()
  block(breakable: true, below: 0.5em)[
    *#b.title* (#b.total rows#if shown < b.total [, first #shown shown]; #if b.csv != none [full table: #raw(b.csv)] else [from #raw(b.source)]).
    #label(b.label)
  ]
  if b.columns.len() > 0 {
    set text(size: if b.columns.len() > 4 { 7pt } else { 8pt }, hyphenate: true)
    set par(justify: false)
    show raw: set text(size: 6.5pt)
    table(
      columns: b.widths.map(w => w * 1fr),
      inset: 3pt,
      stroke: 0.4pt + luma(160),
      table.header(..b.columns.map(c => strong(c))),
      ..b.rows.map(r => r.map(cell)).flatten(),
    )
  }
}

#let panel(p, width: 100%) = {
  if p.file != none {
    image(p.file, width: width)
    [#metadata(p.file) <report-image>]
    align(center, text(size: 8pt)[#p.model#if p.model != "" and p.status != "" [: ]#p.status])
  } else {
    missing(p.model, p.status)
  }
}

#let report-figure(b) = block(breakable: true, width: 100%, above: 1.4em)[
  #heading(level: 2, b.title) #label(b.label)
  #metadata(b.label) <report-figure>
  #if b.caption != "" [*#b.caption* \ ]
  #if b.quote != none {
    if b.quote.text != "" [
      #text(size: 9pt)[Thesis, section #b.quote.section (#b.quote.title): "#b.quote.text"]
    ] else [
      #text(size: 9pt)[The text of section #b.quote.section does not name this figure.]
    ]
  }
  #if b.claims.len() > 0 {
    text(size: 8.5pt)[Claims tied to this figure:]
    set text(size: 8.5pt)
    list(..b.claims.map(spans))
  }
  #if b.note != "" [#text(size: 8.5pt)[#b.note]]
  #block(breakable: false, grid(columns: calc.min(b.panels.len(), 2), column-gutter: 8pt,
    ..b.panels.map(p => panel(p, width: if "width" in b { eval(b.width) } else { 100% }))))
]

#let render(b) = {
  if b.kind == "heading" [
    #heading(level: 2, b.text) #label(b.label)
  ] else if b.kind == "para" {
    par(spans(b.spans))
  } else if b.kind == "list" {
    list(..b.items.map(spans))
  } else if b.kind == "details" {
    block(breakable: true, inset: (left: 8pt), stroke: (left: 0.6pt + luma(180)))[
      #set text(size: 7.5pt)
      #emph(b.title) #list(..b.items.map(spans))
    ]
  } else if b.kind == "missing" {
    missing(b.what, [#raw(b.path) does not exist yet; the pipeline makes it
      (`snakemake -j2 report`).])
  } else if b.kind == "code" {
    block(width: 100%, inset: 6pt, fill: luma(245), raw(b.text, block: true))
  } else if b.kind == "math" {
    math.equation(block: true, eval(b.typst, mode: "math"))
  } else if b.kind == "table" {
    data-table(b)
  } else if b.kind == "figure" {
    report-figure(b)
  } else {
    panic("unknown block kind " + b.kind)
  }
}

// Title page.
#align(center)[
  #v(3cm)
  #text(size: 22pt, weight: "bold", meta.title)
  #v(0.6cm)
  #text(size: 12pt)[A reproduction of the thesis "Biomechanical analysis of the lower limb
    segments during variable speed cycling"]
  #v(0.6cm)
  Built #meta.date from commit #raw(meta.commit)
]
#v(1.5cm)
#outline(title: [Contents], depth: 1)

#for p in doc.pages {
  pagebreak(weak: true)
  [#heading(level: 1, p.title) #label(p.label)]
  context [#metadata((label: p.label, page: here().page())) <report-section>]
  for b in p.blocks { render(b) }
  if p.notebooks.len() > 0 {
    list(..p.notebook_titles.zip(p.notebooks).map(((t, n)) => [#t (#raw(n))]))
  }
}

#context [#metadata(counter(page).final().first()) <report-pages>]
