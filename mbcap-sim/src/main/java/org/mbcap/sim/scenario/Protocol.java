package org.mbcap.sim.scenario;

import java.util.Locale;
import java.util.Optional;
import org.mbcap.protocol.MbcapParams;

/** Which collision avoidance the fleet flies with. */
public enum Protocol {
    /** The paper's protocol. */
    MBCAP_E("mbcap-e"),
    /** The original protocol the paper compares against. */
    MBCAP_I("mbcap-i"),
    /** MBCAP-e extended for conflicts among more than two UAVs (issue 20). */
    MBCAP_E_PLUS("mbcap-e+"),
    /** No protocol: the missions flown blind, for the reference flight times and collisions. */
    NONE("none");

    private final String label;

    Protocol(String label) {
        this.label = label;
    }

    /** Returns the name used in files and on the command line. */
    public String label() {
        return label;
    }

    /** Returns the preset, or empty for {@link #NONE}. */
    public Optional<MbcapParams> preset() {
        return switch (this) {
            case MBCAP_E -> Optional.of(MbcapParams.MBCAP_E);
            case MBCAP_I -> Optional.of(MbcapParams.MBCAP_I);
            case MBCAP_E_PLUS -> Optional.of(MbcapParams.MBCAP_E_PLUS);
            case NONE -> Optional.empty();
        };
    }

    /** Parses "mbcap-e", "mbcap-i", "mbcap-e+" or "none", in any case. */
    public static Optional<Protocol> parse(String text) {
        String t = text.trim().toLowerCase(Locale.ROOT);
        for (Protocol p : values()) {
            if (p.label.equals(t)) {
                return Optional.of(p);
            }
        }
        return Optional.empty();
    }
}
