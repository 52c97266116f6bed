<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS participant profile that the sd2 launcher (run_stack.py) gives its node processes and itself
  when ROS_AUTOMATIC_DISCOVERY_RANGE is LOCALHOST and the user has set no profile of their own
  (FASTRTPS_DEFAULT_PROFILES_FILE / FASTDDS_DEFAULT_PROFILES_FILE, ./DEFAULT_FASTRTPS_PROFILES.xml).

  Only the discovery timing differs from Fast DDS's defaults; transports, locators and initial peers stay
  what rmw_fastrtps sets up for LOCALHOST (unicast to 127.0.0.1 only, no multicast: checked with strace).

  Why (seen in the launcher's start-up traces, not confirmed in Fast DDS's code): a participant that
  started after another was seen by it at once, but itself saw the other one only at that one's next
  periodic announcement (every 3 s by default); the first tick waited up to 3 s for that. Measured under a load average of 5-7 (docs/benchmarks.md, "Start-up"):
  per-node start-up with recording 3.8-5.2 s without this profile, 2.6-3.3 s with 0.5 s, 2.4 s with
  0.2 s (3 runs each) (connected within 0.06 s of the last node's start). The lease (how long a silent participant is
  kept) stays 20 s. Cost: each participant sends one small DATA(p) per known peer and initial peer port
  5 times a second, on loopback.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="sd2_localhost_discovery" is_default_profile="true">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>20</sec><nanosec>0</nanosec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>200000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
