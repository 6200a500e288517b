package org.mbcap.sim.scenario;

import org.mbcap.control.ControlSecurity;
import org.mbcap.control.ControlSocket;

/**
 * How the UAVs of a real-time run answer the fleet companion's control protocol
 * (docs/protocol.md), over real UDP, as the deployment jar does.
 *
 * @param socket the control port to serve; the run owns it from now on and closes it
 * @param security the fleet key, or insecure
 * @param waitStart whether the UAVs wait on the ground for {@code setup} and {@code start}
 *     (each then takes off its start delay after its start), instead of starting at once
 * @param software the software version the status reports
 */
public record ControlSettings(ControlSocket socket, ControlSecurity security, boolean waitStart,
        String software) {

    /** Checks the parts are present. */
    public ControlSettings {
        if (socket == null || security == null || software == null) {
            throw new IllegalArgumentException("socket, security and software are required");
        }
    }
}
