"""Monitors: faults detected from what a real vessel observes of itself, never from the simulator's
injection (issue 19 item 2). Each is a small class fed observations with their bus time that returns
its Condition (missions.monitors.condition); the mission runner holds one VesselMonitors per vessel
(missions.monitors.board) and says each raise and rectify, which the backend makes alarms.

    navigation.NavigationMonitor   Nav silent, not valid, GNSS lost or rejected, deviations too large
    gnss.GnssMonitor               the GNSS receiver's own reported deviations (GST) above their bounds
    azimuth.AzimuthMonitor(pod)    a pod's azimuth that stands still while its commands are away from it
    thrust.ThrustMonitor(pod)      a pod that delivers much less force than it has been commanded
    tracking.TrackingMonitor       the position error to the reference above a bound for a time
    lidar.LidarMonitor             no lidar scan while a docking phase needs it
    wind.WindMonitor               the mean wind above the vessel's limit
    link.LinkMonitor               no operator console connected for a time (wall time)

Thresholds and dwell times are choices in missions/config.py.
"""
