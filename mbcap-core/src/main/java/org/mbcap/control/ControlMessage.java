package org.mbcap.control;

/** The body of a control message: a status, a command or an ack. */
public sealed interface ControlMessage permits StatusReport, Command, Ack {

    /** Returns the kind of message. */
    MessageType type();
}
