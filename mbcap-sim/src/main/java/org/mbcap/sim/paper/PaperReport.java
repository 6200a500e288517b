package org.mbcap.sim.paper;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.mbcap.log.AtomicFiles;

/**
 * Writes reproduced sections into an output folder: their CSV and SVG files, their section of
 * {@code paper.md} (replacing an earlier run's section of the same key, keeping the others),
 * and {@code index.html}, which shows every section of paper.md on one page.
 */
final class PaperReport {

    private static final Pattern SECTION = Pattern.compile(
            "<!-- section:([a-z0-9]+) -->\\n(.*?)<!-- end:\\1 -->\\n", Pattern.DOTALL);
    private static final String HEAD = "# mbcap reproduces the MBCAP paper (Sensors 2019, "
            + "Section 5)\n\nEvery table and figure of the paper's Section 5, flown by "
            + "mbcap-sim, next to the paper's own numbers (docs/paper/paper-results.json). "
            + "Regenerate with `java -jar mbcap-sim/target/mbcap-sim.jar paper all`.\n\n";

    private PaperReport() {
    }

    /** Writes {@code sections} and the run summary into {@code dir}; returns paper.md. */
    static Path write(Path dir, List<Section> sections, String summary) throws IOException {
        Files.createDirectories(dir);
        for (Section s : sections) {
            for (Map.Entry<String, String> f : s.files().entrySet()) {
                AtomicFiles.writeString(dir.resolve(f.getKey()), f.getValue(), false);
            }
        }
        Path md = dir.resolve("paper.md");
        Map<String, String> kept = new LinkedHashMap<>();
        if (Files.exists(md)) {
            Matcher m = SECTION.matcher(Files.readString(md));
            while (m.find()) {
                kept.put(m.group(1), m.group(2));
            }
        }
        for (Section s : sections) {
            kept.put(s.key(), "## " + s.title() + "\n\n" + s.markdown());
        }
        kept.put("run", "## This run\n\n" + summary + "\n\n");
        StringBuilder out = new StringBuilder(HEAD);
        for (String key : order(kept)) {
            out.append("<!-- section:").append(key).append(" -->\n").append(kept.get(key))
                    .append("<!-- end:").append(key).append(" -->\n");
        }
        AtomicFiles.writeString(md, out.toString(), false);
        AtomicFiles.writeString(dir.resolve("index.html"), PaperHtml.render(out.toString(),
                dir), false);
        return md;
    }

    /** Orders sections as the paper does, the run summary last. */
    private static List<String> order(Map<String, String> sections) {
        List<String> keys = new ArrayList<>(PaperCatalogue.keys());
        keys.add("run");
        keys.retainAll(sections.keySet());
        for (String k : sections.keySet()) {
            if (!keys.contains(k)) {
                keys.add(keys.size() - 1, k);
            }
        }
        return keys;
    }
}
