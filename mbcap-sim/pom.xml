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

  <artifactId>mbcap-sim</artifactId>
  <name>mbcap-sim</name>
  <description>Fast-time and real-time simulation of MBCAP fleets: virtual multicopters, channel, experiments.</description>

  <dependencies>
    <dependency>
      <groupId>org.mbcap</groupId>
      <artifactId>mbcap-core</artifactId>
    </dependency>
    <dependency>
      <groupId>org.mbcap</groupId>
      <artifactId>mbcap-uav</artifactId>
    </dependency>
    <dependency>
      <groupId>info.picocli</groupId>
      <artifactId>picocli</artifactId>
    </dependency>
  </dependencies>
</project>
