<?xml version="1.0"?>
<!DOCTYPE robot SYSTEM "robot.dtd">
<robot name="r"><link name="a"/></robot>
