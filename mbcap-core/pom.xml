<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.mbcap</groupId>
    <artifactId>mbcap-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
  </parent>

  <artifactId>mbcap-core</artifactId>
  <name>mbcap-core</name>
  <description>The MBCAP protocol, written once against Clock, Radio and Copter.</description>

  <dependencies>
    <dependency>
      <groupId>org.locationtech.jts</groupId>
      <artifactId>jts-core</artifactId>
    </dependency>
    <dependency>
      <groupId>org.locationtech.proj4j</groupId>
      <artifactId>proj4j</artifactId>
    </dependency>
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
    </dependency>
    <dependency>
      <groupId>com.tngtech.archunit</groupId>
      <artifactId>archunit-junit5</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>com.code-intelligence</groupId>
      <artifactId>jazzer-junit</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>
  <properties>
    <!-- Fuzzing (issue 7, docs/fuzzing.md): which harnesses, for how long each, how many inputs
         (0 = no limit). The normal suite fuzzes every harness for a few seconds; -Pfuzz runs
         them for as long as asked. -->
    <fuzz.target>*FuzzTest</fuzz.target>
    <fuzz.duration>5s</fuzz.duration>
    <fuzz.runs>0</fuzz.runs>
  </properties>

  <build>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <configuration>
          <!-- Fuzz harnesses run in their own execution below, each in its own JVM. -->
          <excludes combine.children="append">
            <exclude>**/*FuzzTest.java</exclude>
          </excludes>
        </configuration>
        <executions>
          <execution>
            <!-- Jazzer fuzzes one @FuzzTest per JVM, so no fork is reused. -->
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
              </systemPropertyVariables>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>

  <profiles>
    <profile>
      <!-- ./mvnw -Pfuzz -pl mbcap-core [-Dfuzz.target=BeaconCodecFuzzTest] [-Dfuzz.runs=10000000]
           [-Dfuzz.duration=1h]: only the harnesses, for ten minutes each unless told. -->
      <id>fuzz</id>
      <properties>
        <fuzz.duration>10m</fuzz.duration>
      </properties>
      <build>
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
      </build>
    </profile>
  </profiles>
</project>
