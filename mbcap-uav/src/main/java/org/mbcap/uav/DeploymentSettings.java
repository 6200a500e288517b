package org.mbcap.uav;

import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import org.mbcap.mission.Mission;
import org.mbcap.control.FleetKey;
import org.mbcap.protocol.MbcapParams;
import org.mbcap.uav.mavlink.LinkSpec;
import org.mbcap.uav.mavlink.gcs.LiveFleet;

/**
 * Everything a deployment needs, checked by the command line before anything is opened.
 *
 * @param fc the flight controller's link
 * @param missionFile the mission file, for logs
 * @param mission the mission read from it
 * @param beacons where beacons are broadcast
 * @param uavId the UAV id (the largest MAC unless given)
 * @param idSource how the id was chosen ("mac" or "option")
 * @param params the protocol's parameters
 * @param logDir the folder for run.json, events.jsonl and path.csv
 * @param config the settings from {@code --config}
 * @param autostart whether to take off as soon as the set-up is done
 * @param commandLine the arguments, for run.json
 * @param fleetKey the fleet key that authenticates commands, status and (signed) beacons;
 *     empty with {@code --insecure} (bench tests, logged)
 * @param requireAuth whether beacons that are not properly signed are ignored
 * @param controlPort the UDP port of the control protocol
 * @param force whether to fly a mission whose first waypoint is far from home (the one
 *     pre-flight check {@code --force} overrides)
 * @param live the ground stations shown the flight and the telemetry log ({@code --gcs},
 *     {@code --tlog})
 */
public record DeploymentSettings(LinkSpec fc, Path missionFile, Mission mission,
        BeaconTarget beacons, long uavId, String idSource, MbcapParams params, Path logDir,
        UavConfig config, boolean autostart, List<String> commandLine,
        Optional<FleetKey> fleetKey, boolean requireAuth, int controlPort, boolean force,
        LiveFleet.Settings live) {

    /** Copies the command line and checks that requiring signed beacons comes with a key. */
    public DeploymentSettings {
        commandLine = List.copyOf(commandLine);
        if (requireAuth && fleetKey.isEmpty()) {
            throw new IllegalArgumentException("--require-auth needs --fleet-key");
        }
    }
}
