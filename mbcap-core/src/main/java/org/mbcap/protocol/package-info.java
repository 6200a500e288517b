/**
 * MBCAP's rules as values, without threads or clocks (paper §4): {@link
 * org.mbcap.protocol.Figure2} is the state machine of Fig. 2 as a step function, {@code
 * step(state, input at t) -> (next state, commands, events)}, over the {@link
 * org.mbcap.protocol.DetectorState} values; {@link org.mbcap.protocol.RiskDetector}, {@link
 * org.mbcap.protocol.PathPredictor} and {@link org.mbcap.protocol.BrakeModel} answer its
 * questions. {@link org.mbcap.protocol.MbcapParams} holds the presets MBCAP-e and MBCAP-i.
 *
 * <p>Nothing here may use locks, atomics or threads (ProtocolConcurrencyTest): who calls a
 * step, and when, is {@code org.mbcap.runtime}'s business.
 */
package org.mbcap.protocol;
