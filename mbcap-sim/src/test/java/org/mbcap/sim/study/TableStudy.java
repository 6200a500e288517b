package org.mbcap.sim.study;

import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;

/**
 * A small study for the record machinery's tests: run i keeps numbers that JSON must carry to
 * the bit (a third of i, NaN, infinities, -0.0), and its outputs are those numbers' exact bits
 * in one file. Runs whose index is in {@code failing} throw; every flight is counted.
 */
final class TableStudy implements Study {

    /** What a run keeps. */
    record Row(int index, double third, double[] specials, long bits) {
    }

    private final int size;
    private final Set<Integer> failing;
    private final List<Integer> flown = new ArrayList<>();

    TableStudy(int size, Set<Integer> failing) {
        this.size = size;
        this.failing = Set.copyOf(failing);
    }

    @Override
    public StudyDefinition definition() {
        ObjectNode a = JsonNodeFactory.instance.objectNode();
        a.put("size", size);
        return new StudyDefinition("table-test", a, "table-test " + size);
    }

    @Override
    public List<StudyRun> runs() {
        List<StudyRun> runs = new ArrayList<>();
        for (int i = 0; i < size; i++) {
            int k = i;
            runs.add(new StudyRun("row." + k, "row " + k, () -> {
                synchronized (flown) {
                    flown.add(k);
                }
                if (failing.contains(k)) {
                    throw new IllegalStateException("row " + k + " fails\non purpose");
                }
                double third = k / 3.0;
                return new Flown(ResultJson.toJson(new Row(k, third, new double[] {Double.NaN,
                    Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, -0.0, 0.1 + 0.2,
                    Double.MIN_VALUE}, Double.doubleToRawLongBits(third))), k * 0.1);
            }));
        }
        return runs;
    }

    /** Writes one line a run: every number's raw bits, read back from the records. */
    @Override
    public StudyReport write(StudyResults results, Path out) throws IOException {
        StringBuilder b = new StringBuilder();
        for (StudyRun r : runs()) {
            Row row = results.result(r.id(), Row.class);
            b.append(row.index()).append(' ').append(Long.toHexString(Double
                    .doubleToRawLongBits(row.third())));
            for (double d : row.specials()) {
                b.append(' ').append(Long.toHexString(Double.doubleToRawLongBits(d)));
            }
            b.append('\n');
        }
        b.append("simulated ").append(results.simulatedSeconds()).append('\n');
        Files.createDirectories(out);
        Path file = out.resolve("table.txt");
        Files.writeString(file, b.toString());
        return StudyReport.of(file);
    }

    /** Returns the indices flown so far, in the order they started. */
    List<Integer> flown() {
        synchronized (flown) {
            return List.copyOf(flown);
        }
    }
}
