/**
 * The beacon of paper §4.3 and Fig. 3: the {@link org.mbcap.beacon.Beacon} record, its wire
 * format ({@link org.mbcap.beacon.BeaconCodec}, little-endian as reference §2.1 HEAD), and the
 * Listener's store of the newest beacon per sender ({@link org.mbcap.beacon.BeaconTable}).
 *
 * <p>{@link org.mbcap.beacon.ProtocolState} lives here because it is part of the wire format
 * (the {@code mode} field); the state machine that moves between the states is in
 * {@code org.mbcap.protocol}.
 */
package org.mbcap.beacon;
