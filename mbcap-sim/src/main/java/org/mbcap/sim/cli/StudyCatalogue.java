package org.mbcap.sim.cli;

import java.util.List;
import org.mbcap.sim.paper.PaperStudy;
import org.mbcap.sim.paper.RobustnessStudy;
import org.mbcap.sim.paper.SafetyStudy;
import org.mbcap.sim.scenario.ScenarioException;
import org.mbcap.sim.study.Manifest;
import org.mbcap.sim.study.Study;
import org.mbcap.sim.study.StudyDefinition;
import org.mbcap.sim.study.StudyException;
import org.mbcap.sim.sweep.SweepStudy;

/**
 * Every kind of study this build knows, to rebuild a study from a folder's {@code study.json}
 * for {@code merge} and {@code status}. A new study adds its kind here (docs/cluster.md, "A new
 * study").
 */
final class StudyCatalogue {

    /** The kinds, for messages. */
    static final List<String> KINDS = List.of(PaperStudy.KIND, RobustnessStudy.KIND,
            SafetyStudy.KIND, SweepStudy.KIND);

    private StudyCatalogue() {
    }

    /**
     * Rebuilds the study of {@code m}.
     *
     * @throws StudyException if the kind is unknown, or the study's files (a sweep) changed
     *     since its records were flown
     * @throws ScenarioException if a sweep file no longer reads
     */
    static Study rebuild(Manifest m) throws StudyException, ScenarioException {
        StudyDefinition d = m.study();
        Study s;
        try {
            s = switch (d.kind()) {
                case PaperStudy.KIND -> PaperStudy.of(d);
                case RobustnessStudy.KIND -> RobustnessStudy.of(d);
                case SafetyStudy.KIND -> SafetyStudy.of(d);
                case SweepStudy.KIND -> SweepStudy.of(d);
                default -> throw new StudyException("study kind '" + d.kind() + "' is unknown "
                        + "to this build (it knows " + String.join(", ", KINDS) + ")");
            };
        } catch (IllegalArgumentException e) {
            throw new StudyException("study.json: the arguments of `" + d.title() + "` do not "
                    + "make a study: " + e.getMessage());
        }
        if (!s.definition().sameStudy(d)) {
            throw new StudyException("`" + d.title() + "` changed since its records were "
                    + "flown (" + d.arguments() + " then, " + s.definition().arguments()
                    + " now)");
        }
        return s;
    }
}
