//! A document written at once as Markdown (figures linked as SVG files) and as self-contained
//! HTML (figures inlined).

/// The two renderings under construction.
#[derive(Default)]
pub struct Doc {
    /// Markdown text.
    pub markdown: String,
    /// HTML body.
    html: String,
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Inline Markdown subset for HTML: `code` and **bold**.
fn inline(s: &str) -> String {
    let mut out = String::new();
    let e = escape(s);
    let mut code = false;
    let mut bold = false;
    let mut rest = e.as_str();
    while let Some(c) = rest.chars().next() {
        if rest.starts_with("**") {
            out.push_str(if bold { "</b>" } else { "<b>" });
            bold = !bold;
            rest = &rest[2..];
            continue;
        }
        if c == '`' {
            out.push_str(if code { "</code>" } else { "<code>" });
            code = !code;
        } else {
            out.push(c);
        }
        rest = &rest[c.len_utf8()..];
    }
    out
}

impl Doc {
    /// A heading of level 1–3.
    pub fn heading(&mut self, level: usize, text: &str) {
        self.markdown
            .push_str(&format!("{} {text}\n\n", "#".repeat(level)));
        self.html
            .push_str(&format!("<h{level}>{}</h{level}>\n", inline(text)));
    }

    /// A paragraph.
    pub fn para(&mut self, text: &str) {
        self.markdown.push_str(text);
        self.markdown.push_str("\n\n");
        self.html.push_str(&format!("<p>{}</p>\n", inline(text)));
    }

    /// A bulleted list.
    pub fn bullets(&mut self, items: &[String]) {
        self.html.push_str("<ul>\n");
        for i in items {
            self.markdown.push_str(&format!("- {i}\n"));
            self.html.push_str(&format!("<li>{}</li>\n", inline(i)));
        }
        self.markdown.push('\n');
        self.html.push_str("</ul>\n");
    }

    /// A table.
    pub fn table(&mut self, headers: &[&str], rows: &[Vec<String>]) {
        self.markdown
            .push_str(&format!("| {} |\n", headers.join(" | ")));
        self.markdown
            .push_str(&format!("|{}\n", "---|".repeat(headers.len())));
        self.html.push_str("<table>\n<tr>");
        for h in headers {
            self.html.push_str(&format!("<th>{}</th>", inline(h)));
        }
        self.html.push_str("</tr>\n");
        for r in rows {
            let cells: Vec<String> = r.iter().map(|c| c.replace('|', "\\|")).collect();
            self.markdown
                .push_str(&format!("| {} |\n", cells.join(" | ")));
            self.html.push_str("<tr>");
            for c in r {
                self.html.push_str(&format!("<td>{}</td>", inline(c)));
            }
            self.html.push_str("</tr>\n");
        }
        self.markdown.push('\n');
        self.html.push_str("</table>\n");
    }

    /// A figure: the SVG file `file` (linked in Markdown, inlined in HTML) and its caption.
    pub fn figure(&mut self, file: &str, svg: &str, caption: &str) {
        self.markdown
            .push_str(&format!("![{file}]({file})\n\n*{caption}*\n\n"));
        let body = svg.find("<svg").map(|i| &svg[i..]).unwrap_or(svg);
        self.html.push_str(&format!(
            "<figure>\n{body}\n<figcaption>{}</figcaption>\n</figure>\n",
            inline(caption)
        ));
    }

    /// The complete HTML page.
    pub fn html_page(&self, title: &str) -> String {
        format!(
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>\nbody {{ font-family: sans-serif; max-width: 60em; margin: 2em auto; line-height: 1.45; }}\ntable {{ border-collapse: collapse; margin: 1em 0; font-size: 0.9em; }}\ntd, th {{ border: 1px solid #bbb; padding: 0.2em 0.5em; text-align: right; }}\nfigure {{ margin: 1.5em 0; }}\nfigcaption {{ font-size: 0.9em; color: #333; }}\ncode {{ background: #f3f3f3; }}\n</style>\n</head>\n<body>\n{}</body>\n</html>\n",
            escape(title),
            self.html
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_cells_escape_the_bar() {
        let mut d = Doc::default();
        d.table(&["a"], &[vec!["|v|".into()]]);
        assert!(d.markdown.contains("| \\|v\\| |"));
        assert!(d.html_page("t").contains("<td>|v|</td>"));
    }

    #[test]
    fn inline_markup_and_escapes() {
        assert_eq!(
            inline("a < b, `x` **y**"),
            "a &lt; b, <code>x</code> <b>y</b>"
        );
    }
}
