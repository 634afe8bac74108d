"""Builds one lesson page in one language; every string comes in both languages."""
import html
import json
import re

from mathml import math, spoken

LESSONS = [
    ("01-dh-frames.html", "D-H frames: assigning them and reading the table", "D-H 坐标系：建立坐标系与读懂参数表"),
    ("02-forward-kinematics.html", "Forward and inverse kinematics, and the errors in the hand derivation",
     "正运动学与逆运动学，以及手工推导中的错误"),
    ("03-newton-euler.html", "Newton–Euler, step by step", "牛顿-欧拉法，逐步推导"),
    ("04-motion.html", "The torques along a motion", "沿运动的力矩"),
    ("05-control.html", "Controlling LittleRA", "LittleRA 的控制"),
]
OTHER = {"en": "zh-CN", "zh-CN": "en"}
LANG_NAME = {"en": "English", "zh-CN": "简体中文"}
INLINE = re.compile(r"\$(.+?)\$")


def inl(s):
    """Prose with $...$ inline math."""
    return INLINE.sub(lambda m: math(m.group(1)), s)


class Page:
    def __init__(self, lang, number=None):
        self.lang = lang
        self.number = number
        self.parts = []
        self.fig = 0
        self.tab = 0
        self.ex = 0

    def t(self, en, zh):
        return en if self.lang == "en" else zh

    def add(self, s):
        self.parts.append(s)

    def h2(self, id, en, zh):
        self.add(f'<h2 id="{id}">{inl(self.t(en, zh))}</h2>')

    def h3(self, id, en, zh):
        self.add(f'<h3 id="{id}">{inl(self.t(en, zh))}</h3>')

    def p(self, en, zh, cls=None):
        c = f' class="{cls}"' if cls else ""
        self.add(f"<p{c}>{inl(self.t(en, zh))}</p>")

    def ul(self, *items, ordered=False):
        tag = "ol" if ordered else "ul"
        lis = "".join(f"<li>{inl(self.t(en, zh))}</li>" for en, zh in items)
        self.add(f"<{tag}>{lis}</{tag}>")

    def eq(self, tex, no=None, label=None):
        if isinstance(tex, tuple):
            tex = self.t(*tex)
        n = f'<span class="eqno">({no})</span>' if no else ""
        lab = f'<span class="eqlabel">{inl(self.t(*label))}</span>' if label else ""
        lines = [x.strip() for x in tex.split(r"\break")]
        if len(lines) == 1:
            body = math(tex, display=True)
        else:
            body = '<div class="lines">' + "".join(
                math(x, display=True).replace("<math", '<math class="cont"', 1) if k else math(x, display=True)
                for k, x in enumerate(lines)) + "</div>"
        self.add(f'<div class="eq">{lab}{body}{n}</div>')

    def compare(self, left, right):
        """Two matrices side by side: (label_en, label_zh, tex, ok)."""
        out = '<div class="compare">'
        for en, zh, tex, ok in (left, right):
            cls = "right" if ok else "wrong"
            mark = "✓" if ok else "✗"
            out += (f'<div class="{cls}"><p class="tag"><span aria-hidden="true">{mark}</span> '
                    f"{inl(self.t(en, zh))}</p>{math(tex, display=True)}</div>")
        self.add(out + "</div>")

    def widget(self, en, zh, expect=None, **attrs):
        """A live figure. expect: what the figure must show, from the kit's numbers
        (tests/browser/lessons/lessons.test.js reads it from data-expect and checks the widget)."""
        self.fig += 1
        a = {"model": "littlera", "units": "deg", "controls": "none", "height": "340"}
        a.update({k: str(v) for k, v in attrs.items()})
        a["lang"] = self.lang
        order = ["model", "tip", "tool", "q", "qd", "qdd", "units", "view", "motion", "control", "joint", "step", "controls", "height", "meshes", "lang", "exercise"]
        attr = " ".join(f'{k}="{html.escape(a[k])}"' for k in order if k in a)
        label = self.t("Figure", "图")
        fallback = self.t(
            "Interactive figure: it needs a browser with JavaScript modules and WebAssembly.",
            "交互图：需要支持 JavaScript 模块和 WebAssembly 的浏览器。")
        fid = f"fig-{self.number}-{self.fig}"
        data = f' data-expect="{html.escape(json.dumps(expect, ensure_ascii=False))}"' if expect else ""
        self.add(
            f'<figure class="widget" id="{fid}"{data}>\n'
            f'<littlera-arm {attr}>{fallback}</littlera-arm>\n'
            f'<figcaption><span class="fignum">{label} {self.number}.{self.fig}</span> '
            f"{inl(self.t(en, zh))}</figcaption>\n</figure>")

    def table(self, head, rows, caption=None, cls=None, ret=False):
        """head: list of (en, zh); rows: list of lists of str or (en, zh). ret: return
        the HTML (to place inside an exercise) instead of adding it."""
        self.tab += 1

        def cell(c):
            if isinstance(c, tuple):
                c = self.t(*c)
            return inl(c)

        def header(c):
            # A header that is only an expression gets its plain reading as a name.
            if isinstance(c, tuple):
                c = self.t(*c)
            only = re.fullmatch(r"\s*\$(.+?)\$\s*", c)
            return math(only.group(1), label=spoken(only.group(1))) if only else inl(c)

        cap = ""
        if caption:
            label = self.t("Table", "表")
            cap = (f'<caption><span class="fignum">{label} {self.number}.{self.tab}</span> '
                   f"{inl(self.t(*caption))}</caption>")
        c = f' class="{cls}"' if cls else ""
        out = f"<div class=\"table-wrap\"><table{c}>{cap}<thead><tr>"
        out += "".join(f'<th scope="col">{header(h)}</th>' for h in head)
        out += "</tr></thead><tbody>"
        for r in rows:
            out += "<tr>" + "".join(
                (f'<th scope="row">{header(x)}</th>' if k == 0 else f"<td>{cell(x)}</td>")
                for k, x in enumerate(r)) + "</tr>"
        out += "</tbody></table></div>"
        if ret:
            return out
        self.add(out)

    def objectives(self, goals, craig):
        """The lesson's learning objectives and the sections of Craig it rests on."""
        lis = "".join(f"<li>{inl(self.t(en, zh))}</li>" for en, zh in goals)
        self.add(f'<section class="objectives" aria-labelledby="objectives">'
                 f'<h2 id="objectives">{self.t("What you will be able to do", "学习目标")}</h2>'
                 f'<p>{self.t("After this lesson you can:", "学完本课，你能够：")}</p><ul>{lis}</ul>'
                 f'<p class="craig">{inl(self.t(*craig))}</p></section>')

    def exercise(self, id, title, task, check):
        """Work to hand in: the task, then (folded) the numbers to check a result against.
        task and check: lists of (en, zh) paragraphs or HTML strings, or one pair."""
        self.ex += 1

        def paras(xs):
            xs = [xs] if isinstance(xs, tuple) else xs
            return "".join(x if isinstance(x, str) else f"<p>{inl(self.t(*x))}</p>" for x in xs)
        label = self.t("Exercise", "练习")
        self.add(f'<section class="exercise" id="{id}" aria-labelledby="{id}-h">'
                 f'<h3 id="{id}-h"><span class="fignum">{label} {self.number}.{self.ex}</span> '
                 f'{inl(self.t(*title))}</h3>{paras(task)}'
                 f'<details><summary>{self.t("Numbers to check your result against (open after your attempt)", "核对用的数值（完成之后再展开）")}'
                 f'</summary>{paras(check)}</details></section>')

    def details(self, q, a):
        self.add(f"<details><summary>{inl(self.t(*q))}</summary><p>{inl(self.t(*a))}</p></details>")

    def body(self):
        return "\n".join(self.parts)


def document(lang, file, title, body, *, lesson=None, depth=2, head_extra="", widget=True):
    """The whole HTML file. depth: folders below web/ (2 for web/lessons/en/)."""
    other = OTHER[lang]
    up = "../" * depth
    t = (lambda en, zh: en if lang == "en" else zh)
    site = t("LittleRA lessons", "LittleRA 课程")
    crumbs = [f'<a href="{up}index.html">{t("LittleRA kit", "LittleRA 工具包")}</a>',
              f'<a href="index.html">{site}</a>']
    if lesson is not None:
        crumbs.append(f'<span aria-current="page">{t("Lesson", "第")} {lesson}{t("", " 课")}</span>')
    sep = ' <span class="sep" aria-hidden="true">›</span> '
    switch = (f'<a class="lang-switch" href="../{other}/{file}" hreflang="{other}" lang="{other}">'
              f'{LANG_NAME[other]}</a>')
    pager = ""
    if lesson is not None:
        links = []
        if lesson > 1:
            f, en, zh = LESSONS[lesson - 2]
            links.append(f'<a class="prev" rel="prev" href="{f}"><span class="dir">'
                         f'{t("← Previous", "← 上一课")}</span> {lesson - 1}. {t(en, zh)}</a>')
        else:
            links.append(f'<a class="prev" href="index.html"><span class="dir">'
                         f'{t("← All lessons", "← 全部课程")}</span></a>')
        if lesson < len(LESSONS):
            f, en, zh = LESSONS[lesson]
            links.append(f'<a class="next" rel="next" href="{f}"><span class="dir">'
                         f'{t("Next →", "下一课 →")}</span> {lesson + 1}. {t(en, zh)}</a>')
        else:
            links.append(f'<a class="next" href="index.html"><span class="dir">'
                         f'{t("All lessons →", "全部课程 →")}</span></a>')
        pager = f'<nav class="pager" aria-label="{t("Lessons", "课程")}">{"".join(links)}</nav>'
    foot = t(
        f'Part of the <a href="{up}index.html">LittleRA kit</a>. The figures are the kit\'s '
        f'<code>&lt;littlera-arm&gt;</code> widget; every number in them is computed by the kit\'s '
        f'Rust core, compiled to WebAssembly. <a href="../{other}/{file}" hreflang="{other}" lang="{other}">'
        f'{LANG_NAME[other]}</a>',
        f'本页属于 <a href="{up}index.html">LittleRA 工具包</a>。图中是工具包的 '
        f'<code>&lt;littlera-arm&gt;</code> 组件，其中所有数值都由工具包的 Rust 核心（编译为 WebAssembly）计算。'
        f'<a href="../{other}/{file}" hreflang="{other}" lang="{other}">{LANG_NAME[other]}</a>')
    widget_tag = f'<script type="module" src="{up}widget/littlera-widget.js"></script>\n' if widget else ""
    return f"""<!DOCTYPE html>
<html lang="{lang}">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<meta name="color-scheme" content="light dark">
<title>{html.escape(title)} · {site}</title>
<link rel="stylesheet" href="../lessons.css">
<link rel="alternate" hreflang="{other}" href="../{other}/{file}">
{widget_tag}<script type="module" src="../lessons.js"></script>
{head_extra}</head>
<body>
<header class="top">
<nav class="crumbs" aria-label="{t("Breadcrumb", "导航")}">{sep.join(crumbs)}</nav>
{switch}
</header>
<main>
{body}
</main>
{pager}
<footer>
<p>{foot}</p>
</footer>
</body>
</html>
"""
