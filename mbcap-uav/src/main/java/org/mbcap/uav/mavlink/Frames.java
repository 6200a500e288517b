package org.mbcap.uav.mavlink;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;

/** MAVLink frames in a byte array (a UDP datagram), decoded as the link decodes them. */
public final class Frames {

    private Frames() {
    }

    /** Returns the messages of {@code data[0..length)} that decode; the rest is skipped. */
    public static List<InboundMessage> decode(byte[] data, int length) {
        FrameDecoder decoder = new FrameDecoder(new ByteArrayInputStream(data, 0, length),
                new LinkCounters());
        List<InboundMessage> out = new ArrayList<>();
        try {
            while (true) {
                out.add(decoder.next());
            }
        } catch (IOException endOfData) {
            return out;
        }
    }
}
