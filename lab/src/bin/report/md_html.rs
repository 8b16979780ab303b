//! The report's Markdown to HTML for the page: tables become `<table>`s (so they fit
//! and scroll instead of running off the screen as `<pre>` text), `#` headings become
//! headings, other lines paragraphs, and fenced blocks stay `<pre>`. Only the subset the
//! report writes: inline code in backticks, `**bold**`, no links.

use std::fmt::Write as _;

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Inline markup: `code` and **bold**, after escaping.
fn inline(s: &str) -> String {
    let e = escape(s);
    let mut out = String::new();
    for (k, part) in e.split('`').enumerate() {
        if k % 2 == 1 {
            let _ = write!(out, "<code>{part}</code>");
        } else {
            for (j, p) in part.split("**").enumerate() {
                if j % 2 == 1 {
                    let _ = write!(out, "<b>{p}</b>");
                } else {
                    out.push_str(p);
                }
            }
        }
    }
    out
}

fn cells(line: &str) -> Vec<&str> {
    let t = line.trim().trim_start_matches('|').trim_end_matches('|');
    t.split('|').map(str::trim).collect()
}

fn is_rule(line: &str) -> bool {
    let t = line.trim();
    t.starts_with('|') && t.chars().all(|c| matches!(c, '|' | '-' | ':' | ' '))
}

pub fn to_html(md: &str) -> String {
    let mut out = String::new();
    let lines: Vec<&str> = md.lines().collect();
    let mut i = 0;
    while i < lines.len() {
        let line = lines[i];
        let t = line.trim();
        if t.starts_with("```") {
            out.push_str("<pre>");
            i += 1;
            while i < lines.len() && !lines[i].trim().starts_with("```") {
                let _ = writeln!(out, "{}", escape(lines[i]));
                i += 1;
            }
            out.push_str("</pre>\n");
            i += 1;
            continue;
        }
        if t.starts_with('|') && i + 1 < lines.len() && is_rule(lines[i + 1]) {
            let right: Vec<bool> = cells(lines[i + 1])
                .iter()
                .map(|c| c.ends_with(':'))
                .collect();
            out.push_str("<div style=\"overflow-x:auto\"><table class=\"md\">\n<tr>");
            for c in cells(line) {
                let _ = write!(out, "<th>{}</th>", inline(c));
            }
            out.push_str("</tr>\n");
            i += 2;
            while i < lines.len() && lines[i].trim().starts_with('|') {
                out.push_str("<tr>");
                for (k, c) in cells(lines[i]).into_iter().enumerate() {
                    let align = if right.get(k).copied().unwrap_or(false) {
                        " style=\"text-align:right\""
                    } else {
                        ""
                    };
                    let _ = write!(out, "<td{align}>{}</td>", inline(c));
                }
                out.push_str("</tr>\n");
                i += 1;
            }
            out.push_str("</table></div>\n");
            continue;
        }
        if let Some(h) = t.strip_prefix("#### ") {
            let _ = writeln!(out, "<h5>{}</h5>", inline(h));
        } else if let Some(h) = t.strip_prefix("### ") {
            let _ = writeln!(out, "<h4>{}</h4>", inline(h));
        } else if let Some(h) = t.strip_prefix("## ") {
            let _ = writeln!(out, "<h3>{}</h3>", inline(h));
        } else if let Some(h) = t.strip_prefix("# ") {
            let _ = writeln!(out, "<h3>{}</h3>", inline(h));
        } else if !t.is_empty() {
            // A paragraph: this line and the following non-empty, non-special ones.
            let mut para = vec![t];
            while i + 1 < lines.len() {
                let n = lines[i + 1].trim();
                if n.is_empty() || n.starts_with('|') || n.starts_with('#') || n.starts_with("```")
                {
                    break;
                }
                para.push(n);
                i += 1;
            }
            let _ = writeln!(out, "<p>{}</p>", inline(&para.join(" ")));
        }
        i += 1;
    }
    out
}

/// The tables' style, for the page's `<style>`.
pub const STYLE: &str = "table.md{border-collapse:collapse;font-size:12px;margin:6px 0}table.md td,table.md th{border:1px solid #ccc;padding:2px 6px}table.md th{background:#f3f3f3}";
