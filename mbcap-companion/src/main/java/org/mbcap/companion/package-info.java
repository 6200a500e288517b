/**
 * {@code mbcap-companion}, the fleet controller (reference §10's PC Companion as a CLI): one
 * command class per verb of the control protocol (docs/protocol.md) over {@link
 * org.mbcap.companion.FleetLink}, signed with the fleet key; {@link
 * org.mbcap.companion.FleetView} and {@link org.mbcap.companion.StatusTable} show the fleet's
 * status, and {@link org.mbcap.companion.ExitCodes} is the one table of its exit codes.
 */
package org.mbcap.companion;
