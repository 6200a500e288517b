package org.mbcap.control;

import java.util.Optional;
import org.mbcap.copter.Copter;
import org.mbcap.mission.FlightPlan;
import org.mbcap.runtime.UavNode;

/**
 * What a {@link ControlAgent} serves: one UAV.
 *
 * @param id the UAV id
 * @param copter its copter
 * @param node its MBCAP node, or empty when it flies without the protocol
 * @param plan its mission (to tell a finished mission from a landing)
 * @param experiment what setup and start do on it
 * @param started whether the experiment is already running (no setup or start expected)
 * @param software the software version its status reports
 */
public record AgentSetup(long id, Copter copter, Optional<UavNode> node, FlightPlan plan,
        Experiment experiment, boolean started, String software) {

    /** Checks the parts are present. */
    public AgentSetup {
        if (copter == null || node == null || plan == null || experiment == null
                || software == null) {
            throw new IllegalArgumentException("copter, node, plan, experiment and software "
                    + "are required");
        }
        if (node.isPresent() && node.get().id() != id) {
            throw new IllegalArgumentException("node " + node.get().id() + " is not UAV " + id);
        }
    }
}
