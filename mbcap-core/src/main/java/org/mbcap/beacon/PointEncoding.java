package org.mbcap.beacon;

/**
 * How a beacon carries its predicted points: MBCAP-e sends UTM coordinates as float64 (24
 * bytes a point), MBCAP-i as float32 (12 bytes a point), which rounds a UTM northing to about
 * half a metre (paper §4.4, "Location accuracy").
 */
public enum PointEncoding {
    /** Three float64 per point: MBCAP-e. */
    DOUBLE(24),
    /** Three float32 per point: MBCAP-i. */
    FLOAT(12);

    private final int bytesPerPoint;

    PointEncoding(int bytesPerPoint) {
        this.bytesPerPoint = bytesPerPoint;
    }

    /** Returns the bytes one point occupies on the wire. */
    public int bytesPerPoint() {
        return bytesPerPoint;
    }
}
