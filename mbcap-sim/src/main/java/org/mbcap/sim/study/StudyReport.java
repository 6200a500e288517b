package org.mbcap.sim.study;

import java.nio.file.Path;
import java.util.Objects;
import java.util.Optional;

/**
 * What writing a study's outputs gave: the main report, whether the study's own checks hold,
 * and a verdict line for the console.
 *
 * @param report the file to read first (paper.md, robustness.md, sweep.md, ...)
 * @param holds whether every check of the study holds (true for studies without checks)
 * @param verdict one sentence about the checks, if the study has any
 */
public record StudyReport(Path report, boolean holds, Optional<String> verdict) {

    /** Checks the parts. */
    public StudyReport {
        Objects.requireNonNull(report, "report");
        Objects.requireNonNull(verdict, "verdict");
    }

    /** A report of a study without checks. */
    public static StudyReport of(Path report) {
        return new StudyReport(report, true, Optional.empty());
    }
}
