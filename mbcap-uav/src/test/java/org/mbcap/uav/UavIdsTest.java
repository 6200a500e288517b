package org.mbcap.uav;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;

/** The UAV id from MAC addresses: unsigned 48 bits, the largest wins. */
class UavIdsTest {

    private static byte[] mac(int... b) {
        byte[] m = new byte[b.length];
        for (int i = 0; i < b.length; i++) {
            m[i] = (byte) b[i];
        }
        return m;
    }

    @Test
    void aMacIsReadAsAnUnsigned48BitNumberFirstByteMostSignificant() {
        assertThat(UavIds.toLong(mac(0xff, 0xff, 0xff, 0xff, 0xff, 0xff))).hasValue(
                0xFFFF_FFFF_FFFFL);
        assertThat(UavIds.toLong(mac(0xb8, 0x27, 0xeb, 0x01, 0x02, 0x03))).hasValue(
                0xB827_EB01_0203L);
        assertThat(UavIds.toLong(mac(0, 0, 0, 0, 0, 0))).isEmpty();
        assertThat(UavIds.toLong(mac(1, 2, 3))).isEmpty();
        assertThat(UavIds.toLong(null)).isEmpty();
    }

    @Test
    void theLargestMacWinsEvenWhenItsFirstByteIsNegativeAsAJavaByte() {
        // 0xdc... is negative as a signed byte; a signed comparison would pick 0x7f...
        List<byte[]> macs = List.of(mac(0x7f, 0xff, 0xff, 0xff, 0xff, 0xff),
                mac(0xdc, 0xa6, 0x32, 0x00, 0x00, 0x01), mac(0xb8, 0x27, 0xeb, 0xff, 0xff,
                        0xff), mac(1, 2));
        assertThat(UavIds.largest(macs)).hasValue(0xDCA6_3200_0001L);
        assertThat(UavIds.largest(List.of())).isEmpty();
    }

    @Test
    void thisHostHasAnIdWithinFortyEightBits() {
        // The test machine has at least one up interface with a MAC (eth0 or a veth).
        long id = UavIds.fromNetworkInterfaces();
        assertThat(id).isPositive().isLessThanOrEqualTo(0xFFFF_FFFF_FFFFL);
    }
}
