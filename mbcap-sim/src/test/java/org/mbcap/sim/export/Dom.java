package org.mbcap.sim.export;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import javax.xml.parsers.DocumentBuilderFactory;
import javax.xml.parsers.ParserConfigurationException;
import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.NodeList;
import org.xml.sax.SAXException;

/** Parses the exports' XML (KML, SVG, the XHTML report) and finds elements in it. */
final class Dom {

    static final String SVG = "http://www.w3.org/2000/svg";
    static final String XHTML = "http://www.w3.org/1999/xhtml";

    private Dom() {
    }

    /** Parses {@code xml}, failing the test on any well-formedness error. */
    static Document parse(String xml) {
        return parse(new ByteArrayInputStream(xml.getBytes(StandardCharsets.UTF_8)));
    }

    static Document parse(InputStream in) {
        try {
            DocumentBuilderFactory f = DocumentBuilderFactory.newInstance();
            f.setNamespaceAware(true);
            f.setFeature("http://apache.org/xml/features/nonvalidating/load-external-dtd", false);
            return f.newDocumentBuilder().parse(in);
        } catch (ParserConfigurationException | SAXException | IOException e) {
            throw new AssertionError("not well-formed XML: " + e.getMessage(), e);
        }
    }

    /** Returns the elements {@code ns:tag}. */
    static List<Element> elements(Document doc, String ns, String tag) {
        NodeList nodes = doc.getElementsByTagNameNS(ns, tag);
        List<Element> out = new ArrayList<>(nodes.getLength());
        for (int i = 0; i < nodes.getLength(); i++) {
            out.add((Element) nodes.item(i));
        }
        return out;
    }

    /** Returns the elements {@code ns:tag} whose class list holds {@code cssClass}. */
    static List<Element> withClass(Document doc, String ns, String tag, String cssClass) {
        List<Element> out = new ArrayList<>();
        for (Element e : elements(doc, ns, tag)) {
            if (Arrays.asList(e.getAttribute("class").split(" ")).contains(cssClass)) {
                out.add(e);
            }
        }
        return out;
    }

    /** Returns the descendants {@code ns:tag} of {@code root} with class {@code cssClass}. */
    static List<Element> withClass(Element root, String ns, String tag, String cssClass) {
        NodeList nodes = root.getElementsByTagNameNS(ns, tag);
        List<Element> out = new ArrayList<>();
        for (int i = 0; i < nodes.getLength(); i++) {
            Element e = (Element) nodes.item(i);
            if (Arrays.asList(e.getAttribute("class").split(" ")).contains(cssClass)) {
                out.add(e);
            }
        }
        return out;
    }

    /** Returns the first element {@code ns:tag} whose class list holds {@code cssClass}. */
    static Element first(Document doc, String ns, String tag, String cssClass) {
        List<Element> found = withClass(doc, ns, tag, cssClass);
        if (found.isEmpty()) {
            throw new AssertionError("no <" + tag + " class=" + cssClass + ">");
        }
        return found.get(0);
    }
}
