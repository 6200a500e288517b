package org.mbcap.sim.sitl;

import io.dronefleet.mavlink.common.FileTransferProtocol;
import java.util.Arrays;

/**
 * The virtual copter has no file system: it answers every MAVLink FTP request at once, so a
 * ground station that tries FTP first (MAVProxy and QGroundControl fetch "@PARAM/param.pck")
 * falls back to PARAM_REQUEST_LIST straight away instead of waiting out its FTP timeouts.
 * ResetSessions and TerminateSession are acknowledged (there is no session to end); every
 * other operation gets a NAK, FileNotFound for the ones that name a path, UnknownCommand
 * otherwise. The payload layout is MAVLink FTP's: seq (uint16, little-endian), session,
 * opcode, size, req_opcode, burst_complete, padding, offset (uint32), data.
 */
final class FtpRefusal {

    /** FTP opcodes. */
    static final int TERMINATE_SESSION = 1;
    static final int RESET_SESSIONS = 2;
    static final int LIST_DIRECTORY = 3;
    static final int OPEN_FILE_RO = 4;
    static final int ACK = 128;
    static final int NAK = 129;
    /** FTP error codes. */
    static final int ERR_UNKNOWN_COMMAND = 7;
    static final int ERR_FILE_NOT_FOUND = 10;

    private static final int PAYLOAD = 251;
    private static final int HEADER = 12;

    private FtpRefusal() {
    }

    /** Returns the answer to {@code request}, addressed back to {@code from}. */
    static FileTransferProtocol answer(FileTransferProtocol request, Sender from) {
        byte[] in = Arrays.copyOf(request.payload(), PAYLOAD);
        int seq = (in[0] & 0xFF) | (in[1] & 0xFF) << 8;
        int opcode = in[3] & 0xFF;
        byte[] out = new byte[PAYLOAD];
        int reply = seq + 1 & 0xFFFF;
        out[0] = (byte) reply;
        out[1] = (byte) (reply >> 8);
        out[2] = in[2];
        out[5] = (byte) opcode;
        if (opcode == TERMINATE_SESSION || opcode == RESET_SESSIONS) {
            out[3] = (byte) ACK;
        } else {
            out[3] = (byte) NAK;
            out[4] = 1;
            out[HEADER] = (byte) (opcode == OPEN_FILE_RO || opcode == LIST_DIRECTORY
                    || isPathOp(opcode) ? ERR_FILE_NOT_FOUND : ERR_UNKNOWN_COMMAND);
        }
        return FileTransferProtocol.builder().targetNetwork(0).targetSystem(from.systemId())
                .targetComponent(from.componentId()).payload(out).build();
    }

    /** CreateFile 6, RemoveFile 8, CreateDirectory 9, RemoveDirectory 10, OpenFileWO 11,
     *  Rename 13, CalcFileCRC32 14: operations on a path. */
    private static boolean isPathOp(int opcode) {
        return opcode == 6 || opcode >= 8 && opcode <= 11 || opcode == 13 || opcode == 14;
    }
}
