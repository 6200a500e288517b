package org.mbcap.sim.paper;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * One table or figure of the paper, reproduced: its files (CSV, SVG) and its Markdown section
 * with the paper's numbers beside ours.
 *
 * @param key the name used on the command line and for files ("table1", "fig5a", ...)
 * @param title the section's heading
 * @param markdown the section's body
 * @param files file name to content, in order (CSV first, then SVG)
 */
record Section(String key, String title, String markdown, Map<String, String> files) {

    /** Copies the files, keeping their order. */
    Section {
        files = Collections.unmodifiableMap(new LinkedHashMap<>(files));
    }

    /** Returns the files given as name, content pairs, in that order. */
    static Map<String, String> files(String... nameContent) {
        Map<String, String> m = new LinkedHashMap<>();
        for (int i = 0; i < nameContent.length; i += 2) {
            m.put(nameContent[i], nameContent[i + 1]);
        }
        return m;
    }
}
