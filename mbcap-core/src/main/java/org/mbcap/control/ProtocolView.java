package org.mbcap.control;

import org.mbcap.beacon.ProtocolState;
import org.mbcap.protocol.ProtocolActivity;

/**
 * The MBCAP side of a UAV's status.
 *
 * @param activity running, on hold, or stopped by the companion
 * @param state the Fig. 2 state
 * @param idAvoiding the UAV it is dealing with, or -1
 * @param event the 16-bit event counter of its beacons (reference §3.6)
 */
public record ProtocolView(ProtocolActivity activity, ProtocolState state, long idAvoiding,
        int event) {

    /** Checks the fields. */
    public ProtocolView {
        if (activity == null || state == null) {
            throw new IllegalArgumentException("activity and state are required");
        }
        if (event < 0 || event > 0xFFFF) {
            throw new IllegalArgumentException("event is a 16-bit counter: " + event);
        }
    }
}
