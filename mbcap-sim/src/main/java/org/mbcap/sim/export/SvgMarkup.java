package org.mbcap.sim.export;

/**
 * Accumulates SVG (or XHTML) markup with every attribute value and text escaped, so what it
 * builds is always well-formed XML.
 */
final class SvgMarkup {

    /** The SVG namespace, declared on every root {@code <svg>}. */
    static final String SVG_NAMESPACE = "http://www.w3.org/2000/svg";

    /** The font stack of all figures: the platform's UI sans-serif. */
    static final String FONT =
            "system-ui, -apple-system, 'Segoe UI', Roboto, 'Helvetica Neue', Arial, sans-serif";

    private final StringBuilder out;

    SvgMarkup() {
        this(1024);
    }

    SvgMarkup(int capacity) {
        out = new StringBuilder(capacity);
    }

    /** Opens {@code <svg>} with a {@code 0 0 width height} viewBox, so it scales. */
    SvgMarkup openSvg(double width, double height, String cssClass, String label) {
        return open("svg", "xmlns", SVG_NAMESPACE, "class", cssClass,
                "viewBox", "0 0 " + num(width) + " " + num(height),
                "width", num(width), "height", num(height), "role", "img", "aria-label", label,
                "font-family", FONT);
    }

    /** Opens element {@code tag} with attributes given as name, value pairs. */
    SvgMarkup open(String tag, String... attributes) {
        out.append('<').append(tag);
        attributes(attributes);
        out.append('>');
        return this;
    }

    /** Closes element {@code tag}. */
    SvgMarkup close(String tag) {
        out.append("</").append(tag).append('>');
        return this;
    }

    /** Writes the empty element {@code tag} with attributes given as name, value pairs. */
    SvgMarkup leaf(String tag, String... attributes) {
        out.append('<').append(tag);
        attributes(attributes);
        out.append("/>");
        return this;
    }

    /** Writes element {@code tag} holding the escaped {@code text}. */
    SvgMarkup text(String tag, String text, String... attributes) {
        open(tag, attributes);
        out.append(XmlText.escape(text));
        return close(tag);
    }

    /** Writes a {@code <title>}, which browsers show as a tooltip of its parent. */
    SvgMarkup title(String text) {
        return text("title", text);
    }

    /** Appends markup that is already well-formed, such as another builder's output. */
    SvgMarkup raw(String markup) {
        out.append(markup);
        return this;
    }

    /** Appends a newline, to keep the output readable line by line. */
    SvgMarkup newline() {
        out.append('\n');
        return this;
    }

    @Override
    public String toString() {
        return out.toString();
    }

    /** Formats a coordinate or length: at most 2 decimals, no trailing zeros. */
    static String num(double v) {
        return Decimals.trimmed(v, 2);
    }

    private void attributes(String[] attributes) {
        if (attributes.length % 2 != 0) {
            throw new IllegalArgumentException("attributes come in name, value pairs");
        }
        for (int i = 0; i < attributes.length; i += 2) {
            out.append(' ').append(attributes[i]).append("=\"")
                    .append(XmlText.escape(attributes[i + 1])).append('"');
        }
    }
}
