from glob import glob

from setuptools import find_packages, setup

package_name = "fwuav_mpc"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/config", glob("config/*.yaml")),  # the node's params file
        ("share/" + package_name + "/launch", glob("launch/*.launch.xml")),  # ros2 launch fwuav_mpc ...
    ],
    package_data={package_name: ["policies/*.npz", "policies/*.json"]},  # the shipped policy of the learned controller
    include_package_data=True,
    install_requires=["setuptools"],
    zip_safe=False,
    maintainer="fwuav developers",
    maintainer_email="fwuav@example.com",
    description="Model-predictive controller of the fwuav flapping-wing UAV.",
    license="BSD-3-Clause",
    tests_require=["pytest"],
    entry_points={"console_scripts": ["mpc_node = fwuav_mpc.ros.mpc_node:main",
                                      "controller_node = fwuav_mpc.ros.controller_node:main"]},
)
