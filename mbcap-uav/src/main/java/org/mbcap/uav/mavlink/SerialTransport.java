package org.mbcap.uav.mavlink;

import com.fazecast.jSerialComm.SerialPort;
import java.io.BufferedInputStream;
import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * A serial port through jSerialComm, set up as mavlink-notes §5.1 says: 8N1, no flow control,
 * and semi-blocking reads that never time out (a read timeout would end MAVLink parsing with
 * an exception or a false end of stream, §5.2). Closing the port ends a blocked read.
 */
final class SerialTransport implements Transport {

    private final SerialPort port;
    private final InputStream in;
    private final OutputStream out;
    private final String description;

    private SerialTransport(SerialPort port, String description) {
        this.port = port;
        this.in = new BufferedInputStream(port.getInputStream());
        this.out = new BufferedOutputStream(port.getOutputStream());
        this.description = description;
    }

    static SerialTransport open(LinkSpec.Serial spec) throws IOException {
        if (!Files.exists(Path.of(spec.device()))) {
            throw new IOException("no such serial device " + spec.device());
        }
        SerialPort port = SerialPort.getCommPort(spec.device());
        port.setComPortParameters(spec.baud(), 8, SerialPort.ONE_STOP_BIT, SerialPort.NO_PARITY);
        port.setFlowControl(SerialPort.FLOW_CONTROL_DISABLED);
        port.setComPortTimeouts(SerialPort.TIMEOUT_READ_SEMI_BLOCKING, 0, 0);
        // Judge by the return value only: a pty reports ENOTTY yet opens (notes §5.2).
        if (!port.openPort()) {
            throw new IOException("cannot open serial port " + spec.device() + " (error "
                    + port.getLastErrorCode() + " at " + port.getLastErrorLocation()
                    + "; is the user in group dialout, is the serial console disabled?)");
        }
        return new SerialTransport(port, "serial " + spec.device() + " at " + spec.baud()
                + " baud (" + port.getSystemPortPath() + ")");
    }

    @Override
    public InputStream input() {
        return in;
    }

    @Override
    public OutputStream output() {
        return out;
    }

    @Override
    public String describe() {
        return description;
    }

    @Override
    public void close() {
        port.closePort();
    }
}
