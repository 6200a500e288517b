package org.mbcap.sim.export;

import java.io.IOException;
import java.io.Writer;
import java.nio.file.Path;
import java.util.List;
import org.mbcap.log.AtomicFiles;

/**
 * Writes {@link PredictionErrors} as the two CSVs of the reference (§8): {@code
 * <id>_error_per_beacon.csv} and {@code <id>_error_per_time.csv}. Differs from ArduSim: both
 * files carry their key columns (the beacon time; k, the horizon and the sample count), where
 * the reference writes only "max(m),mean(m)" and leaves the row number as the key.
 */
public final class PredictionErrorWriter {

    /** The per-beacon header. */
    public static final String PER_BEACON_HEADER = "t(s),max(m),mean(m)";

    /** The per-horizon header. */
    public static final String PER_TIME_HEADER = "k,horizon(s),max(m),mean(m),samples";

    private PredictionErrorWriter() {
    }

    /**
     * Writes both CSVs into {@code directory}, named after the UAV id, replacing them.
     *
     * @return the per-beacon file, then the per-time file
     */
    public static List<Path> write(PredictionErrors errors, Path directory) throws IOException {
        Path perBeacon = directory.resolve(errors.uavId() + "_error_per_beacon.csv");
        Path perTime = directory.resolve(errors.uavId() + "_error_per_time.csv");
        AtomicFiles.writeText(perBeacon, out -> {
            writePerBeacon(errors, out);
        });
        AtomicFiles.writeText(perTime, out -> {
            writePerTime(errors, out);
        });
        return List.of(perBeacon, perTime);
    }

    /** Writes "t(s),max(m),mean(m)", one row per beacon: t with 9 decimals, errors 3. */
    public static void writePerBeacon(PredictionErrors errors, Writer out) throws IOException {
        out.write(PER_BEACON_HEADER + '\n');
        for (PredictionErrors.PerBeacon b : errors.perBeacon()) {
            out.write(Decimals.fixed(b.t(), 9) + ',' + Decimals.fixed(b.max(), 3) + ','
                    + Decimals.fixed(b.mean(), 3) + '\n');
        }
    }

    /** Writes "k,horizon(s),max(m),mean(m),samples", one row per point index k. */
    public static void writePerTime(PredictionErrors errors, Writer out) throws IOException {
        out.write(PER_TIME_HEADER + '\n');
        for (PredictionErrors.PerHorizon h : errors.perHorizon()) {
            out.write(h.k() + "," + Decimals.trimmed(h.horizon(), 9) + ','
                    + Decimals.fixed(h.max(), 3) + ',' + Decimals.fixed(h.mean(), 3) + ','
                    + h.samples() + '\n');
        }
    }
}
