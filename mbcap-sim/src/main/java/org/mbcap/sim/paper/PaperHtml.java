package org.mbcap.sim.paper;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Renders paper.md as one self-contained HTML page: headings, paragraphs, bullet lists, pipe
 * tables, and each figure's SVG inlined. Only the Markdown PaperReport writes is understood.
 */
final class PaperHtml {

    private static final Pattern FIGURE = Pattern.compile("^!\\[([^]]*)]\\(([^)]+\\.svg)\\)$");
    private static final Pattern BOLD = Pattern.compile("\\*\\*(.+?)\\*\\*");
    private static final Pattern CODE = Pattern.compile("`([^`]+)`");

    private static final String STYLE = """
            body{font:15px/1.5 system-ui,-apple-system,Segoe UI,Roboto,sans-serif;color:#1b2533;
            margin:0;background:#f3f5f8}
            header{background:#13294b;color:#fff;padding:28px 40px}
            header h1{margin:0;font-size:24px}
            main{max-width:1200px;margin:0 auto;padding:20px 40px}
            section{background:#fff;border:1px solid #dde3ea;border-radius:8px;padding:8px 24px;
            margin:18px 0}
            h2{font-size:19px;border-bottom:1px solid #e6eaf0;padding-bottom:6px}
            table{border-collapse:collapse;margin:10px 0;font-size:13px}
            th,td{border-bottom:1px solid #e6eaf0;padding:4px 10px;text-align:left}
            th{background:#f6f8fb}
            td:nth-child(n+2){font-variant-numeric:tabular-nums}
            .figure{margin:12px 0}
            .figure svg{max-width:100%;height:auto;border:1px solid #eef1f5}
            strong{color:#b3261e}
            code{background:#f0f2f5;padding:1px 4px;border-radius:3px}
            """;

    private PaperHtml() {
    }

    static String render(String markdown, Path dir) throws IOException {
        StringBuilder body = new StringBuilder();
        String title = "mbcap reproduces the MBCAP paper";
        boolean inList = false;
        boolean inTable = false;
        boolean inSection = false;
        for (String line : markdown.split("\n")) {
            if (line.startsWith("<!--")) {
                continue;
            }
            if (!line.startsWith("- ") && inList) {
                body.append("</ul>\n");
                inList = false;
            }
            if (!line.startsWith("|") && inTable) {
                body.append("</table>\n");
                inTable = false;
            }
            Matcher fig = FIGURE.matcher(line);
            if (line.startsWith("# ")) {
                title = inline(line.substring(2));
            } else if (line.startsWith("## ")) {
                if (inSection) {
                    body.append("</section>\n");
                }
                body.append("<section><h2>").append(inline(line.substring(3)))
                        .append("</h2>\n");
                inSection = true;
            } else if (line.startsWith("- ")) {
                if (!inList) {
                    body.append("<ul>\n");
                    inList = true;
                }
                body.append("<li>").append(inline(line.substring(2))).append("</li>\n");
            } else if (line.startsWith("|")) {
                if (line.startsWith("|---")) {
                    continue;
                }
                String[] cells = line.substring(1, line.length() - 1).split("\\|");
                String tag = inTable ? "td" : "th";
                if (!inTable) {
                    body.append("<table>\n");
                    inTable = true;
                }
                body.append("<tr>");
                for (String c : cells) {
                    body.append('<').append(tag).append('>').append(inline(c.trim()))
                            .append("</").append(tag).append('>');
                }
                body.append("</tr>\n");
            } else if (fig.matches()) {
                Path svg = dir.resolve(fig.group(2));
                body.append("<div class=\"figure\">");
                body.append(Files.exists(svg) ? stripProlog(Files.readString(svg))
                        : "<p>(" + escape(fig.group(2)) + " not generated in this run)</p>");
                body.append("</div>\n");
            } else if (!line.isBlank()) {
                body.append("<p>").append(inline(line)).append("</p>\n");
            }
        }
        if (inList) {
            body.append("</ul>\n");
        }
        if (inTable) {
            body.append("</table>\n");
        }
        if (inSection) {
            body.append("</section>\n");
        }
        return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>"
                + title + "</title><style>" + STYLE + "</style></head><body><header><h1>"
                + title + "</h1></header><main>\n" + body + "</main></body></html>\n";
    }

    private static String stripProlog(String svg) {
        int i = svg.indexOf("<svg");
        return i < 0 ? svg : svg.substring(i);
    }

    private static String inline(String text) {
        String t = escape(text);
        t = BOLD.matcher(t).replaceAll("<strong>$1</strong>");
        return CODE.matcher(t).replaceAll("<code>$1</code>");
    }

    private static String escape(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
    }
}
