package org.mbcap.sim.scenario;

import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.Collections;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.TreeMap;
import org.mbcap.geo.GeoPoint;
import org.mbcap.protocol.MbcapParams;
import org.mbcap.protocol.MbcapParamsJson;
import org.mbcap.sim.copter.GpsErrorModel;
import org.mbcap.sim.copter.Wind;
import org.mbcap.sim.radio.ChannelConfig;

/**
 * An experiment as data (scenarios/README.md): who flies which mission with which protocol,
 * over which channel, in which wind, with which seed, for how long.
 *
 * @param source where the scenario came from (a file path, or "built-in demo")
 * @param name short name, used in file names
 * @param description one sentence for reports
 * @param seed the run seed; every random stream derives from it
 * @param protocol the protocol flown
 * @param paramOverrides fields of the protocol preset the scenario changes (may be empty)
 * @param origin the run's origin: UTM zone, reference altitude, origin of inline waypoints
 * @param timeLimit longest simulated time [s]
 * @param physicsStep physics step [s]
 * @param channel the wireless channel
 * @param wind constant wind
 * @param gpsError GPS error of every UAV
 * @param copterParams ArduPilot parameters set on every virtual copter (e.g. ANGLE_MAX), in
 *     their units (cdeg, cm/s, ...)
 * @param uavs the UAVs, empty when {@code randomFleet} is given
 * @param randomFleet a random fleet of paper §5.4.1 instead of listed UAVs
 * @param faults the faults injected (issue 7), {@link FaultSpec#NONE} for none
 * @param beaconAuth whether beacons are signed and must be (issue 7)
 */
public record Scenario(String source, String name, String description, long seed,
        Protocol protocol, ObjectNode paramOverrides, GeoPoint origin, double timeLimit,
        double physicsStep, ChannelConfig channel, Wind wind, GpsErrorModel gpsError,
        Map<String, Double> copterParams, List<UavSpec> uavs,
        Optional<RandomFleetSpec> randomFleet, FaultSpec faults, BeaconAuthSpec beaconAuth) {

    /** Copies the mutable parts and checks that exactly one of uavs and randomFleet is given. */
    public Scenario {
        uavs = List.copyOf(uavs);
        paramOverrides = paramOverrides.deepCopy();
        copterParams = Collections.unmodifiableMap(new TreeMap<>(copterParams));
        if (uavs.isEmpty() == randomFleet.isEmpty()) {
            throw new IllegalArgumentException("a scenario lists uavs or asks for a "
                    + "randomFleet, not both or neither");
        }
        if (!(timeLimit > 0) || !(physicsStep > 0 && physicsStep <= 0.1)) {
            throw new IllegalArgumentException("timeLimit must be > 0 s and physicsStep within "
                    + "0-0.1 s");
        }
        Objects.requireNonNull(faults, "faults");
        Objects.requireNonNull(beaconAuth, "beaconAuth");
    }

    /** A scenario without injected faults. */
    public Scenario(String source, String name, String description, long seed,
            Protocol protocol, ObjectNode paramOverrides, GeoPoint origin, double timeLimit,
            double physicsStep, ChannelConfig channel, Wind wind, GpsErrorModel gpsError,
            Map<String, Double> copterParams, List<UavSpec> uavs,
            Optional<RandomFleetSpec> randomFleet) {
        this(source, name, description, seed, protocol, paramOverrides, origin, timeLimit,
                physicsStep, channel, wind, gpsError, copterParams, uavs, randomFleet,
                FaultSpec.NONE, BeaconAuthSpec.OFF);
    }

    /**
     * Returns the protocol's parameters: its preset with the overrides applied; empty when no
     * protocol is flown.
     */
    public Optional<MbcapParams> params() {
        return protocol.preset().map(p -> MbcapParamsJson.withOverrides(p, paramOverrides));
    }

    /** Returns a copy with another seed. */
    public Scenario withSeed(long newSeed) {
        return new Scenario(source, name, description, newSeed, protocol, paramOverrides,
                origin, timeLimit, physicsStep, channel, wind, gpsError, copterParams,
                uavs, randomFleet, faults, beaconAuth);
    }

    /** Returns a copy flying another protocol (the overrides apply to its preset). */
    public Scenario withProtocol(Protocol newProtocol) {
        return new Scenario(source, name, description, seed, newProtocol, paramOverrides,
                origin, timeLimit, physicsStep, channel, wind, gpsError, copterParams,
                uavs, randomFleet, faults, beaconAuth);
    }

    /** Returns a copy with another time limit [s]. */
    public Scenario withTimeLimit(double seconds) {
        return new Scenario(source, name, description, seed, protocol, paramOverrides, origin,
                seconds, physicsStep, channel, wind, gpsError, copterParams, uavs, randomFleet,
                faults, beaconAuth);
    }

    /** Returns a copy with another wind. */
    public Scenario withWind(Wind newWind) {
        return new Scenario(source, name, description, seed, protocol, paramOverrides, origin,
                timeLimit, physicsStep, channel, newWind, gpsError, copterParams,
                uavs, randomFleet, faults, beaconAuth);
    }

    /** Returns a copy with other UAVs. */
    public Scenario withUavs(List<UavSpec> newUavs) {
        return new Scenario(source, name, description, seed, protocol, paramOverrides, origin,
                timeLimit, physicsStep, channel, wind, gpsError, copterParams, newUavs,
                randomFleet, faults, beaconAuth);
    }

    /** Returns a copy setting ArduPilot parameters on every copter. */
    public Scenario withCopterParams(Map<String, Double> params) {
        return new Scenario(source, name, description, seed, protocol, paramOverrides, origin,
                timeLimit, physicsStep, channel, wind, gpsError, params, uavs, randomFleet,
                faults, beaconAuth);
    }

    /** Returns a copy injecting {@code newFaults}. */
    public Scenario withFaults(FaultSpec newFaults) {
        return new Scenario(source, name, description, seed, protocol, paramOverrides, origin,
                timeLimit, physicsStep, channel, wind, gpsError, copterParams, uavs,
                randomFleet, newFaults, beaconAuth);
    }

    /** Returns a copy with beacons signed as {@code auth} says. */
    public Scenario withBeaconAuth(BeaconAuthSpec auth) {
        return new Scenario(source, name, description, seed, protocol, paramOverrides, origin,
                timeLimit, physicsStep, channel, wind, gpsError, copterParams, uavs,
                randomFleet, faults, auth);
    }

    /** Returns a copy with another GPS error on every UAV. */
    public Scenario withGpsError(GpsErrorModel newGpsError) {
        return new Scenario(source, name, description, seed, protocol, paramOverrides, origin,
                timeLimit, physicsStep, channel, wind, newGpsError, copterParams, uavs,
                randomFleet, faults, beaconAuth);
    }

    /** Returns a copy with another channel. */
    public Scenario withChannel(ChannelConfig newChannel) {
        return new Scenario(source, name, description, seed, protocol, paramOverrides, origin,
                timeLimit, physicsStep, newChannel, wind, gpsError, copterParams,
                uavs, randomFleet, faults, beaconAuth);
    }
}
