package org.mbcap.sim.export;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * A table of already formatted cells, for the report's metrics (the paper's Tables 1, 2, 4, 5).
 *
 * @param title the caption
 * @param header the column names
 * @param rows the rows, each as wide as the header
 */
public record Table(String title, List<String> header, List<List<String>> rows) {

    /** Copies the cells and checks that every row is as wide as the header. */
    public Table {
        Objects.requireNonNull(title, "title");
        header = List.copyOf(header);
        if (header.isEmpty()) {
            throw new IllegalArgumentException("a table needs at least one column");
        }
        List<List<String>> copy = new ArrayList<>(rows.size());
        for (List<String> row : rows) {
            if (row.size() != header.size()) {
                throw new IllegalArgumentException("table '" + title + "': row " + copy.size()
                        + " has " + row.size() + " cells, the header " + header.size());
            }
            copy.add(List.copyOf(row));
        }
        rows = List.copyOf(copy);
    }
}
