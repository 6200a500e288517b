/**
 * The fleet control protocol between the companion CLI and the UAVs (docs/protocol.md): 1 Hz
 * {@link org.mbcap.control.StatusReport}s from every UAV, {@link org.mbcap.control.Command}s
 * from the companion, each answered by an {@link org.mbcap.control.Ack}; a compact versioned
 * little-endian encoding ({@link org.mbcap.control.ControlCodec}) with HMAC-SHA256 under a
 * fleet key ({@link org.mbcap.control.FleetKey}), per-sender counters and a time window
 * ({@link org.mbcap.control.ReplayGuard}). The UAV side is {@link
 * org.mbcap.control.ControlAgent}, served on a UDP port by {@link
 * org.mbcap.control.ControlEndpoint}. It replaces the reference's unauthenticated PC Companion
 * messages (reference §10).
 */
package org.mbcap.control;
