<robot name="one"><link name="base"/></robot>
