package org.mbcap.architecture;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.classes;

import com.tngtech.archunit.core.domain.JavaClass;
import com.tngtech.archunit.core.domain.JavaField;
import com.tngtech.archunit.core.domain.JavaMethod;
import com.tngtech.archunit.core.domain.JavaModifier;
import com.tngtech.archunit.core.domain.properties.HasName;
import com.tngtech.archunit.lang.ArchCondition;
import com.tngtech.archunit.lang.ArchRule;
import com.tngtech.archunit.lang.ConditionEvents;
import com.tngtech.archunit.lang.SimpleConditionEvent;
import com.tngtech.archunit.thirdparty.org.objectweb.asm.ClassReader;
import com.tngtech.archunit.thirdparty.org.objectweb.asm.ClassVisitor;
import com.tngtech.archunit.thirdparty.org.objectweb.asm.MethodVisitor;
import com.tngtech.archunit.thirdparty.org.objectweb.asm.Opcodes;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;

/**
 * {@code org.mbcap.protocol} holds no lock, atomic, volatile field or thread: Figure 2 is a
 * function of its inputs and the node ({@code org.mbcap.runtime.UavNode}) serialises one UAV's
 * inputs. ArchUnit sees dependencies, modifiers and method calls; a {@code synchronized}
 * block is only a {@code monitorenter} in the byte code, so that is read from the class file.
 */
final class ProtocolConcurrency {

    /** Types whose use in the protocol means threads or shared memory. */
    private static final Set<String> THREAD_TYPES = Set.of("java.lang.Thread",
            "java.lang.ThreadLocal", "java.lang.InheritableThreadLocal",
            "java.lang.invoke.VarHandle");

    static final ArchRule RULE = classes().that().resideInAPackage("org.mbcap.protocol..")
            .should(holdNoConcurrency())
            .because("Figure 2 is a step function; the node, not the protocol, orders a UAV's "
                    + "inputs (issue 19)");

    private ProtocolConcurrency() {
    }

    private static ArchCondition<JavaClass> holdNoConcurrency() {
        return new ArchCondition<>("use no java.util.concurrent, threads, VarHandles, "
                + "volatile fields or synchronized") {
            @Override
            public void check(JavaClass c, ConditionEvents events) {
                c.getDirectDependenciesFromSelf().forEach(d -> {
                    JavaClass target = d.getTargetClass();
                    String name = target.getName();
                    if (target.getPackageName().startsWith("java.util.concurrent")
                            || THREAD_TYPES.contains(name)
                            || target.isAssignableTo(Thread.class)) {
                        events.add(SimpleConditionEvent.violated(c, d.getDescription()));
                    }
                });
                for (JavaField f : c.getFields()) {
                    if (f.getModifiers().contains(JavaModifier.VOLATILE)) {
                        events.add(SimpleConditionEvent.violated(c,
                                "Field <" + f.getFullName() + "> is volatile"));
                    }
                }
                for (JavaMethod m : c.getMethods()) {
                    if (m.getModifiers().contains(JavaModifier.SYNCHRONIZED)) {
                        events.add(SimpleConditionEvent.violated(c,
                                "Method <" + m.getFullName() + "> is synchronized"));
                    }
                }
                for (String m : synchronizedBlocks(c)) {
                    events.add(SimpleConditionEvent.violated(c, "Method <" + c.getName() + "."
                            + m + "> has a synchronized block"));
                }
            }
        };
    }

    /** The methods of {@code c} with a {@code monitorenter}, read from its class file. */
    static List<String> synchronizedBlocks(HasName c) {
        String resource = "/" + c.getName().replace('.', '/') + ".class";
        List<String> found = new ArrayList<>();
        try (InputStream in = ProtocolConcurrency.class.getResourceAsStream(resource)) {
            if (in == null) {
                throw new IllegalStateException("no class file for " + c.getName());
            }
            new ClassReader(in).accept(new ClassVisitor(Opcodes.ASM9) {
                @Override
                public MethodVisitor visitMethod(int access, String name, String descriptor,
                        String signature, String[] exceptions) {
                    return new MethodVisitor(Opcodes.ASM9) {
                        @Override
                        public void visitInsn(int opcode) {
                            if (opcode == Opcodes.MONITORENTER && !found.contains(name)) {
                                found.add(name);
                            }
                        }
                    };
                }
            }, ClassReader.SKIP_DEBUG);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return found;
    }
}
