<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <groupId>org.mbcap</groupId>
  <artifactId>mbcap-parent</artifactId>
  <version>0.1.0-SNAPSHOT</version>
  <packaging>pom</packaging>

  <name>mbcap</name>
  <description>MBCAP-e: the Mission Based Collision Avoidance Protocol for multicopters, with its
    simulator, deployment jar and fleet companion.</description>
  <licenses>
    <license>
      <name>Apache-2.0</name>
      <url>https://www.apache.org/licenses/LICENSE-2.0</url>
    </license>
  </licenses>

  <modules>
    <module>mbcap-core</module>
    <module>mbcap-uav</module>
    <module>mbcap-sim</module>
    <module>mbcap-companion</module>
  </modules>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <project.reporting.outputEncoding>UTF-8</project.reporting.outputEncoding>
    <!-- Test JVMs per module at once; the modules whose tests mostly wait on real clocks
         (MAVLink start-ups, real-time flights) set 2 (docs/performance.md, "The suite"). -->
    <surefire.forkCount>1</surefire.forkCount>

    <!-- Libraries: each version is pinned here once. -->
    <junit.version>5.14.5</junit.version>
    <jackson.version>2.23.0</jackson.version>
    <jts.version>1.20.0</jts.version>
    <proj4j.version>1.4.1</proj4j.version>
    <mavlink.version>1.1.11</mavlink.version>
    <picocli.version>4.7.7</picocli.version>
    <jserialcomm.version>2.11.4</jserialcomm.version>
    <assertj.version>3.27.7</assertj.version>
    <jqwik.version>1.9.3</jqwik.version>
    <archunit.version>1.5.0</archunit.version>
    <jazzer.version>0.30.0</jazzer.version>
    <!-- Fuzzing (issue 7, docs/fuzzing.md): which harnesses, for how long each, how many inputs
         (0 = no limit). The normal suite fuzzes every harness for a few seconds; -Pfuzz runs
         them for as long as asked. -->
    <fuzz.target>*FuzzTest</fuzz.target>
    <fuzz.duration>5s</fuzz.duration>
    <fuzz.runs>0</fuzz.runs>
    <fuzz.instrument>org.mbcap.**</fuzz.instrument>

    <!-- Build plugins. -->
    <compiler-plugin.version>3.14.1</compiler-plugin.version>
    <surefire-plugin.version>3.5.4</surefire-plugin.version>
    <jar-plugin.version>3.4.2</jar-plugin.version>
    <shade-plugin.version>3.6.1</shade-plugin.version>
    <resources-plugin.version>3.3.1</resources-plugin.version>
    <clean-plugin.version>3.5.0</clean-plugin.version>
    <install-plugin.version>3.1.4</install-plugin.version>
    <deploy-plugin.version>3.1.4</deploy-plugin.version>
    <enforcer-plugin.version>3.6.2</enforcer-plugin.version>
    <checkstyle-plugin.version>3.6.0</checkstyle-plugin.version>
    <checkstyle.version>12.3.1</checkstyle.version>
  </properties>

  <dependencyManagement>
    <dependencies>
      <dependency>
        <groupId>org.junit</groupId>
        <artifactId>junit-bom</artifactId>
        <version>${junit.version}</version>
        <type>pom</type>
        <scope>import</scope>
      </dependency>
      <dependency>
        <groupId>com.fasterxml.jackson</groupId>
        <artifactId>jackson-bom</artifactId>
        <version>${jackson.version}</version>
        <type>pom</type>
        <scope>import</scope>
      </dependency>
      <dependency>
        <groupId>org.mbcap</groupId>
        <artifactId>mbcap-core</artifactId>
        <version>${project.version}</version>
      </dependency>
      <dependency>
        <groupId>org.mbcap</groupId>
        <artifactId>mbcap-uav</artifactId>
        <version>${project.version}</version>
      </dependency>
      <dependency>
        <groupId>org.locationtech.jts</groupId>
        <artifactId>jts-core</artifactId>
        <version>${jts.version}</version>
      </dependency>
      <dependency>
        <groupId>org.locationtech.proj4j</groupId>
        <artifactId>proj4j</artifactId>
        <version>${proj4j.version}</version>
      </dependency>
      <dependency>
        <groupId>io.dronefleet.mavlink</groupId>
        <artifactId>mavlink</artifactId>
        <version>${mavlink.version}</version>
      </dependency>
      <dependency>
        <groupId>info.picocli</groupId>
        <artifactId>picocli</artifactId>
        <version>${picocli.version}</version>
      </dependency>
      <dependency>
        <groupId>com.fazecast</groupId>
        <artifactId>jSerialComm</artifactId>
        <version>${jserialcomm.version}</version>
      </dependency>
      <dependency>
        <groupId>org.assertj</groupId>
        <artifactId>assertj-core</artifactId>
        <version>${assertj.version}</version>
      </dependency>
      <dependency>
        <groupId>net.jqwik</groupId>
        <artifactId>jqwik</artifactId>
        <version>${jqwik.version}</version>
      </dependency>
      <dependency>
        <groupId>com.tngtech.archunit</groupId>
        <artifactId>archunit-junit5</artifactId>
        <version>${archunit.version}</version>
      </dependency>
      <dependency>
        <groupId>com.code-intelligence</groupId>
        <artifactId>jazzer-junit</artifactId>
        <version>${jazzer.version}</version>
      </dependency>
    </dependencies>
  </dependencyManagement>

  <!-- Every module is tested the same way. -->
  <dependencies>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.assertj</groupId>
      <artifactId>assertj-core</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>net.jqwik</groupId>
      <artifactId>jqwik</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <pluginManagement>
      <plugins>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-compiler-plugin</artifactId>
          <version>${compiler-plugin.version}</version>
          <configuration>
            <release>${maven.compiler.release}</release>
            <compilerArgs>
              <!-- jqwik and picocli read parameter names. -->
              <arg>-parameters</arg>
              <arg>-Xlint:all,-serial,-processing</arg>
            </compilerArgs>
          </configuration>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-surefire-plugin</artifactId>
          <version>${surefire-plugin.version}</version>
          <configuration>
            <includes>
              <include>**/*Test.java</include>
              <include>**/*Tests.java</include>
              <include>**/*Properties.java</include>
            </includes>
            <!-- Benchmarks are commands, not timed tests (style.md §1.9). -->
            <excludes>
              <exclude>**/*Bench.java</exclude>
              <!-- Fuzz harnesses run in the "fuzz" execution, each in its own JVM. -->
              <exclude>**/*FuzzTest.java</exclude>
            </excludes>
            <trimStackTrace>false</trimStackTrace>
            <forkCount>${surefire.forkCount}</forkCount>
          </configuration>
          <executions>
            <execution>
              <!-- Jazzer fuzzes one @FuzzTest per JVM, so no fork is reused (docs/fuzzing.md). -->
              <id>fuzz</id>
              <goals>
                <goal>test</goal>
              </goals>
              <configuration>
                <includes combine.self="override">
                  <include>**/${fuzz.target}.java</include>
                </includes>
                <excludes combine.self="override" />
                <reuseForks>false</reuseForks>
                <environmentVariables>
                  <JAZZER_FUZZ>1</JAZZER_FUZZ>
                </environmentVariables>
                <systemPropertyVariables>
                  <jazzer.max_duration>${fuzz.duration}</jazzer.max_duration>
                  <jazzer.max_executions>${fuzz.runs}</jazzer.max_executions>
                  <!-- Coverage of our own code guides the fuzzer; instrumenting every library
                       on the class path only slows the start. -->
                  <jazzer.instrument>${fuzz.instrument}</jazzer.instrument>
                </systemPropertyVariables>
              </configuration>
            </execution>
          </executions>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-jar-plugin</artifactId>
          <version>${jar-plugin.version}</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-shade-plugin</artifactId>
          <version>${shade-plugin.version}</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-resources-plugin</artifactId>
          <version>${resources-plugin.version}</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-clean-plugin</artifactId>
          <version>${clean-plugin.version}</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-install-plugin</artifactId>
          <version>${install-plugin.version}</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-deploy-plugin</artifactId>
          <version>${deploy-plugin.version}</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-enforcer-plugin</artifactId>
          <version>${enforcer-plugin.version}</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-checkstyle-plugin</artifactId>
          <version>${checkstyle-plugin.version}</version>
          <dependencies>
            <dependency>
              <groupId>com.puppycrawl.tools</groupId>
              <artifactId>checkstyle</artifactId>
              <version>${checkstyle.version}</version>
            </dependency>
          </dependencies>
        </plugin>
      </plugins>
    </pluginManagement>

    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-enforcer-plugin</artifactId>
        <executions>
          <execution>
            <id>enforce-build-environment</id>
            <goals>
              <goal>enforce</goal>
            </goals>
            <configuration>
              <rules>
                <requireJavaVersion>
                  <version>[17,)</version>
                </requireJavaVersion>
                <requireMavenVersion>
                  <version>[3.9,)</version>
                  <message>Build with ./mvnw, which pins Maven 3.9.</message>
                </requireMavenVersion>
              </rules>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-checkstyle-plugin</artifactId>
        <configuration>
          <configLocation>${maven.multiModuleProjectDirectory}/build/checkstyle.xml</configLocation>
          <consoleOutput>true</consoleOutput>
          <failOnViolation>true</failOnViolation>
          <violationSeverity>warning</violationSeverity>
          <includeTestSourceDirectory>true</includeTestSourceDirectory>
        </configuration>
        <executions>
          <execution>
            <id>house-style</id>
            <phase>validate</phase>
            <goals>
              <goal>check</goal>
            </goals>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
  <profiles>
    <profile>
      <!-- ./mvnw -Pfuzz -pl mbcap-core,mbcap-uav verify [-Dfuzz.target=BeaconCodecFuzzTest]
           [-Dfuzz.runs=10000000] [-Dfuzz.duration=1h]: only the harnesses, ten minutes each
           unless told. -->
      <id>fuzz</id>
      <properties>
        <fuzz.duration>10m</fuzz.duration>
      </properties>
      <build>
        <pluginManagement>
          <plugins>
            <plugin>
              <groupId>org.apache.maven.plugins</groupId>
              <artifactId>maven-surefire-plugin</artifactId>
              <executions>
                <execution>
                  <id>default-test</id>
                  <configuration>
                    <skip>true</skip>
                  </configuration>
                </execution>
              </executions>
            </plugin>
          </plugins>
        </pluginManagement>
      </build>
    </profile>
  </profiles>
</project>
