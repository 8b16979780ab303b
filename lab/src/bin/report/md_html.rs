//! The report's Markdown to HTML for the page, by pulldown-cmark (CommonMark with GitHub
//! tables). Two changes to its plain output: headings move down two levels (`#` and
//! `##` become `<h3>`, `###` `<h4>`, `####` `<h5>`), under the page's own `<h1>` and
//! `<h2>`; and each table sits in a scrolling `<div class="md">`, so that wide tables
//! scroll instead of running off the screen.

use pulldown_cmark::{Event, HeadingLevel, Options, Parser, Tag, TagEnd, html};

/// The page's level for a heading of the Markdown.
fn page_level(level: HeadingLevel) -> HeadingLevel {
    match level {
        HeadingLevel::H1 | HeadingLevel::H2 => HeadingLevel::H3,
        HeadingLevel::H3 => HeadingLevel::H4,
        _ => HeadingLevel::H5,
    }
}

pub fn to_html(md: &str) -> String {
    let events = Parser::new_ext(md, Options::ENABLE_TABLES).flat_map(|event| match event {
        Event::Start(Tag::Heading {
            level,
            id,
            classes,
            attrs,
        }) => vec![Event::Start(Tag::Heading {
            level: page_level(level),
            id,
            classes,
            attrs,
        })],
        Event::End(TagEnd::Heading(level)) => vec![Event::End(TagEnd::Heading(page_level(level)))],
        Event::Start(Tag::Table(align)) => vec![
            Event::Html("<div class=\"md\" style=\"overflow-x:auto\">".into()),
            Event::Start(Tag::Table(align)),
        ],
        Event::End(TagEnd::Table) => {
            vec![Event::End(TagEnd::Table), Event::Html("</div>\n".into())]
        }
        other => vec![other],
    });
    let mut out = String::with_capacity(md.len() * 3 / 2);
    html::push_html(&mut out, events);
    out
}

/// The tables' style, for the page's `<style>`.
pub const STYLE: &str = "div.md table{border-collapse:collapse;font-size:12px;margin:6px 0}div.md td,div.md th{border:1px solid #ccc;padding:2px 6px}div.md th{background:#f3f3f3}";
