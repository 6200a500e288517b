package org.mbcap.uav;

import java.net.NetworkInterface;
import java.net.SocketException;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.OptionalLong;

/**
 * The UAV id of a real UAV: the largest MAC address of its up interfaces, read as an unsigned
 * 48-bit number, as the paper's implementation does (ARCHITECTURE.md: "a real UAV takes its
 * MAC"). Every UAV of the fleet then has a distinct id without any set-up, and the id decides
 * priority (higher wins).
 */
public final class UavIds {

    private static final int MAC_BYTES = 6;

    private UavIds() {
    }

    /**
     * Returns the largest MAC of the up, non-loopback interfaces of this host.
     *
     * @throws IllegalStateException if there is none, with what to do instead
     */
    public static long fromNetworkInterfaces() {
        List<byte[]> macs = new ArrayList<>();
        try {
            for (NetworkInterface nic : Collections.list(NetworkInterface.getNetworkInterfaces())) {
                if (nic.isUp() && !nic.isLoopback()) {
                    byte[] mac = nic.getHardwareAddress();
                    if (mac != null) {
                        macs.add(mac);
                    }
                }
            }
        } catch (SocketException e) {
            throw new IllegalStateException("cannot list the network interfaces ("
                    + e.getMessage() + "); give --id N", e);
        }
        return largest(macs).orElseThrow(() -> new IllegalStateException("no up network "
                + "interface has a MAC address; give --id N"));
    }

    /** Returns the largest of {@code macs} as unsigned 48-bit numbers; others are skipped. */
    public static OptionalLong largest(List<byte[]> macs) {
        OptionalLong best = OptionalLong.empty();
        for (byte[] mac : macs) {
            OptionalLong v = toLong(mac);
            if (v.isPresent() && (best.isEmpty() || v.getAsLong() > best.getAsLong())) {
                best = v;
            }
        }
        return best;
    }

    /** Reads a 6-byte MAC, first byte most significant; empty for other lengths or all zero. */
    public static OptionalLong toLong(byte[] mac) {
        if (mac == null || mac.length != MAC_BYTES) {
            return OptionalLong.empty();
        }
        long v = 0;
        for (byte b : mac) {
            v = (v << 8) | (b & 0xFF);
        }
        return v == 0 ? OptionalLong.empty() : OptionalLong.of(v);
    }
}
