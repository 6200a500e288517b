package org.mbcap.control;

import java.util.Optional;
import org.mbcap.copter.Copter;
import org.mbcap.geo.UtmProjection;
import org.mbcap.mission.FlightPlan;
import org.mbcap.runtime.UavNode;

/**
 * What a {@link ControlAgent} serves: one UAV.
 *
 * @param id the UAV id
 * @param copter its copter
 * @param node its MBCAP node, or empty when it flies without the protocol
 * @param plan its mission (to tell a finished mission from a landing)
 * @param hooks what setup and start do on it
 * @param started whether the experiment is already running (no setup or start expected)
 * @param software the software version its status reports
 * @param plane the UTM plane its telemetry is in, which its status names so a person can read
 *     the position; empty when not known
 */
public record AgentSetup(long id, Copter copter, Optional<UavNode> node, FlightPlan plan,
        ExperimentHooks hooks, boolean started, String software,
        Optional<UtmProjection> plane) {

    /** Checks the parts are present. */
    public AgentSetup {
        if (copter == null || node == null || plan == null || hooks == null
                || software == null || plane == null) {
            throw new IllegalArgumentException("copter, node, plan, hooks and software "
                    + "are required");
        }
        if (node.isPresent() && node.get().id() != id) {
            throw new IllegalArgumentException("node " + node.get().id() + " is not UAV " + id);
        }
    }

    /** A setup whose UTM plane is not known. */
    public AgentSetup(long id, Copter copter, Optional<UavNode> node, FlightPlan plan,
            ExperimentHooks hooks, boolean started, String software) {
        this(id, copter, node, plan, hooks, started, software, Optional.empty());
    }
}
